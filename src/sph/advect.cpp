#include "sph/advect.h"

namespace gsph::sph {

void predict_velocities(ParticleSet& particles, std::span<const Vec3> accel_m_s2, double dt_s) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) particles.velocity_m_s[i] += dt_s * accel_m_s2[i];
}

void advect_positions(ParticleSet& particles, double dt_s) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) particles.position_m[i] += dt_s * particles.velocity_m_s[i];
}

}  // namespace gsph::sph
