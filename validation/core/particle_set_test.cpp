// Pins ParticleSet: permute, resize and append_from handle every field, including the Gaussian
// ones, and visit_particle_fields lists every field.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/particle_set.h"
#include "core/particle_set_fields.h"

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

TEST(ParticleSet, ResizeGivesNewEntriesTheirFillValues) {
  ParticleSet p = make_numbered_set(2, 1);
  p.resize(4);
  EXPECT_EQ(p.position_m[3], Vec3::Zero());
  EXPECT_EQ(p.mass_kg[3], 0.0);
  EXPECT_EQ(p.opacity[3], 1.0);
  EXPECT_EQ(p.covariance_m2[3], Mat3::Identity());
  EXPECT_EQ(p.deformation.size(), 4u);
  EXPECT_EQ(p.deformation[3], Mat3::Identity());
  EXPECT_EQ(p.id, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(p.seeded[3], 0);
  EXPECT_EQ(p.sh_coefficients.size(), 4u * 3 * 4);
  EXPECT_EQ(p.pressure_pa[1], 5.0);  // existing entries stay
  ParticleSet without_deformation;
  without_deformation.resize(3);
  EXPECT_TRUE(without_deformation.deformation.empty());  // an absent optional field stays absent
}

TEST(ParticleSet, AppendFromCopiesEveryField) {
  const ParticleSet source = make_numbered_set(4, 1);
  ParticleSet p;
  p.sh_degree = 1;
  p.resize(1);  // no deformation here: the first particle gets the identity when it arrives
  p.append_from(source, 2);
  p.append_from(p, 1);  // from itself
  ASSERT_EQ(p.size(), 3u);
  const int block = 3 * p.sh_coefficients_per_channel();
  for (std::size_t i : {1u, 2u}) {
    EXPECT_EQ(p.position_m[i], source.position_m[2]);
    EXPECT_EQ(p.velocity_m_s[i], source.velocity_m_s[2]);
    EXPECT_EQ(p.mass_kg[i], source.mass_kg[2]);
    EXPECT_EQ(p.density_kg_m3[i], source.density_kg_m3[2]);
    EXPECT_EQ(p.pressure_pa[i], source.pressure_pa[2]);
    EXPECT_EQ(p.kappa_density[i], source.kappa_density[2]);
    EXPECT_EQ(p.kappa_divergence[i], source.kappa_divergence[2]);
    EXPECT_EQ(p.covariance_m2[i], source.covariance_m2[2]);
    EXPECT_EQ(p.deformation[i], source.deformation[2]);
    EXPECT_EQ(p.opacity[i], source.opacity[2]);
    EXPECT_EQ(p.id[i], source.id[2]);
    EXPECT_EQ(p.seeded[i], source.seeded[2]);
    for (int k = 0; k < block; ++k)
      EXPECT_EQ(p.sh_coefficients[i * block + k], source.sh_coefficients[2 * block + k]);
  }
  EXPECT_EQ(p.deformation[0], Mat3::Identity());
}

// Every data member but sh_degree is a per-particle vector, and each must be in
// visit_particle_fields: a vector added to ParticleSet without its line there makes the set larger
// than the visited fields (x86-64 layout: sh_degree is padded to a vector's alignment).
TEST(ParticleSet, VisitListsEveryFieldOnce) {
  std::size_t visited = 0;
  std::set<std::string> names;
  visit_particle_fields(ParticleSet{}, [&](const ParticleField& field, auto, const auto&) {
    ++visited;
    names.insert(field.name);
  });
  EXPECT_EQ(names.size(), visited);
  EXPECT_EQ(sizeof(ParticleSet), visited * sizeof(std::vector<double>) + alignof(std::vector<double>));
}

}  // namespace
}  // namespace gsph
