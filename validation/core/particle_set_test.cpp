// Pins ParticleSet::permute: every field, including the Gaussian ones, moves with its particle.
#include <gtest/gtest.h>

#include "core/particle_set.h"

namespace gsph {
namespace {

ParticleSet make_numbered_set(std::size_t n, int sh_degree) {
  ParticleSet p;
  p.sh_degree = sh_degree;
  p.deformation.resize(1);  // opt in to the optional field
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = static_cast<double>(i);
    p.position_m[i] = Vec3(v, 2 * v, 3 * v);
    p.velocity_m_s[i] = Vec3(-v, 0, v);
    p.mass_kg[i] = 10 + v;
    p.density_kg_m3[i] = 1000 + v;
    p.pressure_pa[i] = 5 * v;
    p.kappa_density[i] = 7 * v;
    p.kappa_divergence[i] = 11 * v;
    p.covariance_m2[i] = Mat3::Identity() * (1 + v);
    p.deformation[i] = Mat3::Identity() * (2 + v);
    p.opacity[i] = v / n;
    p.seeded[i] = i % 2;
    for (int k = 0; k < 3 * p.sh_coefficients_per_channel(); ++k)
      p.sh_coefficients[i * 3 * p.sh_coefficients_per_channel() + k] = static_cast<float>(100 * v + k);
  }
  return p;
}

TEST(ParticleSet, PermuteMovesEveryFieldTogether) {
  const std::size_t n = 7;
  ParticleSet p = make_numbered_set(n, 2);
  const ParticleSet original = p;
  const std::vector<Index> order{3, 0, 6, 1, 5, 2, 4};
  p.permute(order);
  const int block = 3 * p.sh_coefficients_per_channel();
  for (std::size_t i = 0; i < n; ++i) {
    const Index o = order[i];
    EXPECT_EQ(p.position_m[i], original.position_m[o]);
    EXPECT_EQ(p.velocity_m_s[i], original.velocity_m_s[o]);
    EXPECT_EQ(p.mass_kg[i], original.mass_kg[o]);
    EXPECT_EQ(p.density_kg_m3[i], original.density_kg_m3[o]);
    EXPECT_EQ(p.pressure_pa[i], original.pressure_pa[o]);
    EXPECT_EQ(p.kappa_density[i], original.kappa_density[o]);
    EXPECT_EQ(p.kappa_divergence[i], original.kappa_divergence[o]);
    EXPECT_EQ(p.covariance_m2[i], original.covariance_m2[o]);
    EXPECT_EQ(p.deformation[i], original.deformation[o]);
    EXPECT_EQ(p.opacity[i], original.opacity[o]);
    EXPECT_EQ(p.id[i], original.id[o]);
    EXPECT_EQ(p.seeded[i], original.seeded[o]);
    for (int k = 0; k < block; ++k)
      EXPECT_EQ(p.sh_coefficients[i * block + k], original.sh_coefficients[o * block + k]);
  }
}

TEST(ParticleSet, PermuteThenInverseRestores) {
  ParticleSet p = make_numbered_set(5, 0);
  const ParticleSet original = p;
  const std::vector<Index> order{4, 2, 0, 1, 3};
  std::vector<Index> inverse(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) inverse[order[i]] = static_cast<Index>(i);
  p.permute(order);
  p.permute(inverse);
  EXPECT_EQ(p.position_m, original.position_m);
  EXPECT_EQ(p.sh_coefficients, original.sh_coefficients);
  EXPECT_EQ(p.id, original.id);
}

TEST(ParticleSet, CentreOfMassIsMassWeighted) {
  ParticleSet p;
  p.resize(2);
  p.position_m = {Vec3(0, 0, 0), Vec3(3, 0, 0)};
  p.mass_kg = {1.0, 2.0};
  EXPECT_DOUBLE_EQ(total_mass_kg(p), 3.0);
  EXPECT_DOUBLE_EQ(centre_of_mass_m(p).x(), 2.0);  // (0*1 + 3*2) / 3
}

}  // namespace
}  // namespace gsph
