// A deterministic particle set with every field filled with distinct values, for output tests.
#pragma once
#include <random>

#include "core/particle_set.h"

namespace gsph::testing_support {

inline ParticleSet sample_particles(std::size_t n, int sh_degree, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet p;
  p.sh_degree = sh_degree;
  p.deformation.resize(1);
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.position_m[i] = Vec3(u(rng), u(rng), u(rng));
    p.velocity_m_s[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    p.mass_kg[i] = 1e-3;
    p.density_kg_m3[i] = 1000 + 10 * u(rng);  // in [1000, 1010]
    p.pressure_pa[i] = 100 * u(rng);
    p.kappa_density[i] = u(rng);
    p.kappa_divergence[i] = u(rng);
    const Mat3 a = Mat3::Random() * 1e-3;
    p.covariance_m2[i] = a * a.transpose() + Mat3::Identity() * 1e-7;  // SPD
    p.deformation[i] = Mat3::Identity() + 0.1 * Mat3::Random();
    p.opacity[i] = u(rng);
    p.id[i] = static_cast<Index>(n - 1 - i);
    p.seeded[i] = i % 3 == 0;
  }
  for (float& c : p.sh_coefficients) c = static_cast<float>(u(rng) - 0.5);
  return p;
}

}  // namespace gsph::testing_support
