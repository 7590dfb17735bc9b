#include "sph/density_and_factor.h"

namespace gsph::sph {

void compute_density_and_factor(ParticleSet& particles, const StepPairs& pairs,
                                const Kernel& kernel, std::vector<double>& factor) {
  const std::size_t n = particles.size();
  factor.resize(n);
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
  const double w0 = kernel.value_at_zero();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x_i = particles.position_m[i];
    double density = particles.mass_kg[i] * w0;
    Vec3 sum_grad = Vec3::Zero();
    double sum_squares = 0;
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      const double m_j = particles.mass_kg[j];
      density += m_j * kernel.value((x_i - particles.position_m[j]).norm());
      const Vec3 g = m_j * pairs.kernels.fluid_grad_w[k].cast<double>();
      sum_grad += g;
      sum_squares += g.squaredNorm();
    }
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k) {
      const double m_b = pairs.boundary_mass_kg[boundary.indices[k]];
      density += m_b * pairs.kernels.boundary_w[k];   // Akinci 2012 Eq. 6
      sum_grad += m_b * pairs.kernels.boundary_grad_w[k];
    }
    particles.density_kg_m3[i] = density;
    const double denominator = sum_grad.squaredNorm() + sum_squares;  // BK17 Eq. 11 over rho_i
    factor[i] = denominator > 0 ? 1.0 / denominator : 0.0;
  }
}

}  // namespace gsph::sph
