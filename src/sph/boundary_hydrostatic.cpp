#include "sph/boundary_hydrostatic.h"

namespace gsph::sph {

void add_wall_hydrostatic_accelerations(const ParticleSet& particles, const StepPairs& pairs,
                                        std::span<const Vec3> boundary_positions_m,
                                        const Vec3& gravity_m_s2, std::vector<Vec3>& accel) {
  const NeighborList& boundary = pairs.neighbors.boundary;
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x_i = particles.position_m[i];
    Vec3 sum = Vec3::Zero();
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k) {
      const Index b = boundary.indices[k];
      const double height_term = gravity_m_s2.dot(boundary_positions_m[b] - x_i);  // (p_b - p_i) / rho_i
      sum += (pairs.boundary_mass_kg[b] * height_term) * pairs.kernels.boundary_grad_w[k];
    }
    accel[i] -= sum / particles.density_kg_m3[i];
  }
}

}  // namespace gsph::sph
