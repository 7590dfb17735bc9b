#include "sph/pressure_update.h"

namespace gsph::sph {

void apply_stiffness_to_velocities(ParticleSet& particles, const StepPairs& pairs,
                                   std::span<const double> stiffness, double scale) {
  const std::size_t n = particles.size();
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
  const double* mass = particles.mass_kg.data();
  const PairGradient* fluid_grad_w = pairs.kernels.fluid_grad_w.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double q_i = stiffness[i];
    Vec3 sum = Vec3::Zero();
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      // No test for q_i + q_j == 0 (most are, in the compression-only solves): such a term adds
      // +-0, which leaves a sum that starts at +0 bitwise unchanged; the branch mispredicted.
      sum += (mass[j] * (q_i + stiffness[j])) * fluid_grad_w[k].cast<double>();
    }
    const double q_boundary = pairs.boundary_pressure_factor * q_i;
    if (q_i != 0)
      for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k)
        sum += (pairs.boundary_mass_kg[boundary.indices[k]] * q_boundary) *
               pairs.kernels.boundary_grad_w[k];
    particles.velocity_m_s[i] -= scale * sum;
  }
}

void compute_density_rate(const ParticleSet& particles, const StepPairs& pairs,
                          std::span<double> rate) {
  for_each_density_rate(particles, pairs, [&](std::size_t i, double s_i) { rate[i] = s_i; });
}

double average_in_order(std::span<const double> values) {
  if (values.empty()) return 0;
  double sum = 0;
  for (double x : values) sum += x;
  return sum / static_cast<double>(values.size());
}

}  // namespace gsph::sph
