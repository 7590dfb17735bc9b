#include "sph/density_and_factor.h"

namespace gsph::sph {

void compute_density_and_factor(ParticleSet& particles, const StepPairs& pairs,
                                std::vector<double>& factor) {
  const std::size_t n = particles.size();
  factor.resize(n);
  const NeighborList& boundary = pairs.neighbors.boundary;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const FluidPairSums& fluid_sums = pairs.kernels.fluid_sums[i];
    double density = fluid_sums.density_kg_m3;
    Vec3 sum_grad = fluid_sums.mass_grad_sum;
    const double sum_squares = fluid_sums.mass_grad_squares;
    Vec3 boundary_grad = Vec3::Zero();
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k) {
      const double m_b = pairs.boundary_mass_kg[boundary.indices[k]];
      density += m_b * pairs.kernels.boundary_w[k];   // Akinci 2012 Eq. 6
      sum_grad += m_b * pairs.kernels.boundary_grad_w[k];
      boundary_grad += m_b * pairs.kernels.boundary_grad_w[k];
    }
    particles.density_kg_m3[i] = density;
    // BK17 Eq. 11 over rho_i. A stiffness at i changes v_i along sum_grad + (c - 1) boundary_grad
    // (the boundary term carries c q_i, pressure_update.h) and the density rate sums sum_grad.
    const double c = pairs.boundary_pressure_factor;
    const double own = c == 1.0 ? sum_grad.squaredNorm()
                                : sum_grad.dot(sum_grad + (c - 1.0) * boundary_grad);
    const double denominator = own + sum_squares;
    factor[i] = denominator > 0 ? 1.0 / denominator : 0.0;
  }
}

}  // namespace gsph::sph
