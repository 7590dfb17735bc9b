#include "sim/initial_state.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include <random>

namespace gsph::sim {

ParticleSet make_fluid_blocks(const CaseSettings& settings) {
  const double r = settings.fluid.particle_radius_m;
  const double spacing = 2 * r;
  std::vector<Vec3> positions, velocities;
  // Count before allocating: a radius typo must be an error, not an out-of-memory abort.
  double total = 0;
  for (const FluidBlockSettings& block : settings.fluid_blocks) {
    double n = 1;
    for (int d = 0; d < 3; ++d) n *= std::max(0.0, std::floor((block.max_m[d] - block.min_m[d]) / spacing + 1e-9));
    total += n;
  }
  constexpr double kMaxParticles = 2e9;  // particle indices are 32-bit (core/types.h)
  if (total > kMaxParticles)
    throw InputError("case", "fluid_blocks / fluid.particle_radius_m",
                     "at most 2e9 particles (32-bit indices; about 1.5 kB of memory each)",
                     std::to_string(static_cast<long long>(total)) + " particles");
  for (const FluidBlockSettings& block : settings.fluid_blocks) {
    std::mt19937 rng(static_cast<std::uint32_t>(block.seed));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    long count[3];
    for (int d = 0; d < 3; ++d)  // 1e-9 spacing of slack: a block of n spacings holds n points
      count[d] = static_cast<long>(std::floor((block.max_m[d] - block.min_m[d]) / spacing + 1e-9));
    for (long c = 0; c < count[2]; ++c)
      for (long b = 0; b < count[1]; ++b)
        for (long a = 0; a < count[0]; ++a) {
          Vec3 x = block.min_m + Vec3(r + a * spacing, r + b * spacing, r + c * spacing);
          Vec3 v = block.velocity_m_s;
          if (block.position_jitter_m > 0)
            x += block.position_jitter_m * Vec3(unit(rng), unit(rng), unit(rng));
          if ((block.velocity_jitter_m_s.array() > 0).any())
            v += block.velocity_jitter_m_s.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng)));
          positions.push_back(x);
          velocities.push_back(v);
        }
  }
  ParticleSet fluid;
  fluid.resize(positions.size());
  const double mass = particle_mass_kg(settings.fluid);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    fluid.position_m[i] = positions[i];
    fluid.velocity_m_s[i] = velocities[i];
    fluid.mass_kg[i] = mass;
    fluid.density_kg_m3[i] = settings.fluid.rest_density_kg_m3;
    fluid.covariance_m2[i] = Mat3::Identity() * (r * r);
  }
  return fluid;
}

}  // namespace gsph::sim
