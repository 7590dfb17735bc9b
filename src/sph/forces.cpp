#include "sph/forces.h"

namespace gsph::sph {

void compute_non_pressure_accelerations(const ParticleSet& particles, const StepPairs& pairs,
                                        const Vec3& gravity_m_s2, double kinematic_viscosity_m2_s,
                                        double support_radius_m, std::vector<Vec3>& accel) {
  const std::size_t n = particles.size();
  accel.resize(n);
  const NeighborList& fluid = pairs.neighbors.fluid;
  const double laplacian_factor = 2.0 * (3 + 2) * kinematic_viscosity_m2_s;  // 2 (d + 2) nu, d = 3
  const double regularisation = 0.01 * support_radius_m * support_radius_m;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 viscous = Vec3::Zero();
    if (kinematic_viscosity_m2_s > 0) {
      const Vec3& x_i = particles.position_m[i];
      const Vec3& v_i = particles.velocity_m_s[i];
      for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
        const Index j = fluid.indices[k];
        const Vec3 x_ij = x_i - particles.position_m[j];
        const Vec3 v_ij = v_i - particles.velocity_m_s[j];
        const double rho_ij = 0.5 * (particles.density_kg_m3[i] + particles.density_kg_m3[j]);
        // One division per pair instead of two.
        viscous += (particles.mass_kg[j] * v_ij.dot(x_ij) /
                    (rho_ij * (x_ij.squaredNorm() + regularisation))) *
                   pairs.kernels.fluid_grad_w[k].cast<double>();
      }
    }
    accel[i] = gravity_m_s2 + laplacian_factor * viscous;
  }
}

void apply_xsph(ParticleSet& particles, const StepPairs& pairs, const Kernel& kernel,
                double xsph_factor, std::vector<Vec3>& scratch) {
  if (xsph_factor == 0) return;
  const std::size_t n = particles.size();
  scratch = particles.velocity_m_s;
  const NeighborList& fluid = pairs.neighbors.fluid;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 sum = Vec3::Zero();
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      const double rho_ij = 0.5 * (particles.density_kg_m3[i] + particles.density_kg_m3[j]);
      const double w_ij = kernel.value((particles.position_m[i] - particles.position_m[j]).norm());
      sum += (particles.mass_kg[j] / rho_ij * w_ij) * (scratch[j] - scratch[i]);
    }
    particles.velocity_m_s[i] = scratch[i] + xsph_factor * sum;
  }
}

}  // namespace gsph::sph
