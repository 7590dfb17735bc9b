#include "sph/pressure_update.h"

namespace gsph::sph {

void apply_stiffness_to_velocities(ParticleSet& particles, const StepPairs& pairs,
                                   std::span<const double> stiffness, double scale) {
  const std::size_t n = particles.size();
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double q_i = stiffness[i];
    Vec3 sum = Vec3::Zero();
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      sum += (particles.mass_kg[j] * (q_i + stiffness[j])) * pairs.kernels.fluid_grad_w[k];
    }
    if (q_i != 0)
      for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k)
        sum += (pairs.boundary_mass_kg[boundary.indices[k]] * q_i) * pairs.kernels.boundary_grad_w[k];
    particles.velocity_m_s[i] -= scale * sum;
  }
}

void compute_density_rate(const ParticleSet& particles, const StepPairs& pairs,
                          std::span<double> rate) {
  const std::size_t n = particles.size();
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& v_i = particles.velocity_m_s[i];
    double sum = 0;
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      sum += particles.mass_kg[j] * (v_i - particles.velocity_m_s[j]).dot(pairs.kernels.fluid_grad_w[k]);
    }
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k)
      sum += pairs.boundary_mass_kg[boundary.indices[k]] * v_i.dot(pairs.kernels.boundary_grad_w[k]);
    rate[i] = sum;
  }
}

double average_in_order(std::span<const double> values) {
  if (values.empty()) return 0;
  double sum = 0;
  for (double x : values) sum += x;
  return sum / static_cast<double>(values.size());
}

}  // namespace gsph::sph
