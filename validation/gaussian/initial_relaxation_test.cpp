// Pins gaussian/initial_relaxation.h: a set at rest density is left alone, an over-compressed one
// is pushed towards rho0 without ever gaining compression, and the result is thread-independent.
#include <gtest/gtest.h>
#include <omp.h>

#include "gaussian/initial_relaxation.h"

namespace gsph::gaussian {
namespace {

ParticleSet cubic_block(int per_axis, double spacing_m) {
  ParticleSet s;
  s.resize(std::size_t(per_axis) * per_axis * per_axis);
  std::size_t n = 0;
  for (int k = 0; k < per_axis; ++k)
    for (int j = 0; j < per_axis; ++j)
      for (int i = 0; i < per_axis; ++i) s.position_m[n++] = spacing_m * Vec3(i, j, k);
  return s;
}

TEST(InitialRelaxation, LatticeAtRestSpacingNeedsNoStep) {
  LatticeFluid fluid;
  ParticleSet set = cubic_block(12, 2 * fluid.particle_radius_m);
  const std::vector<Vec3> before = set.position_m;
  RelaxationSettings settings;
  const RelaxationReport report = relax_particles(set, settings, fluid);
  // The 2r lattice sum of the cubic spline with h = 4r is 0.99997 (< 1): no compression at all.
  EXPECT_EQ(report.initial_compression_percent, 0.0);
  EXPECT_EQ(report.steps, 0);
  EXPECT_EQ(set.position_m, before);
}

TEST(InitialRelaxation, CompressedBlockRelaxesAndIsThreadIndependent) {
  LatticeFluid fluid;
  RelaxationSettings settings;
  settings.max_steps = 20;
  // Spacing 0.9 * 2r: rho / rho0 = 1 / 0.9^3 = 1.37 inside.
  ParticleSet one = cubic_block(10, 0.9 * 2 * fluid.particle_radius_m);
  ParticleSet two = one;
  omp_set_num_threads(1);
  const RelaxationReport a = relax_particles(one, settings, fluid);
  omp_set_num_threads(2);
  const RelaxationReport b = relax_particles(two, settings, fluid);
  EXPECT_GT(a.initial_compression_percent, 10.0);
  // Each step is a density solve that removes the predicted compression; a halving over 20 steps
  // is far below what it does, and any increase would be a sign error.
  EXPECT_LT(a.final_compression_percent, 0.5 * a.initial_compression_percent);
  EXPECT_GT(a.steps, 0);
  EXPECT_EQ(one.position_m, two.position_m);  // bitwise for any thread count (docs/design.md#determinism)
  EXPECT_EQ(a.final_compression_percent, b.final_compression_percent);
}

// A thin real scene: the bulk at rest spacing, one particle 0.3 x 2r from its neighbour. The mean
// compression stays under the 0.1 % target, so a relaxation that stops on the mean alone leaves the
// pair, which the first simulation step then throws apart.
TEST(InitialRelaxation, SingleClosePairIsPushedApart) {
  LatticeFluid fluid;
  const double spacing = 2 * fluid.particle_radius_m;
  ParticleSet set = cubic_block(12, spacing);
  const std::size_t moved = 6 + 12 * (6 + 12 * 6);  // an interior particle (6, 6, 6)
  const std::size_t partner = moved + 1;            // its +x neighbour
  set.position_m[moved].x() += 0.7 * spacing;
  RelaxationSettings settings;
  const RelaxationReport report = relax_particles(set, settings, fluid);
  EXPECT_LT(report.initial_compression_percent, settings.target_compression_percent);
  EXPECT_GT(report.initial_max_compression_percent, 10 * settings.max_compression_percent);
  EXPECT_GT(report.steps, 0);
  EXPECT_LE(report.final_max_compression_percent, settings.max_compression_percent);
  EXPECT_GT((set.position_m[partner] - set.position_m[moved]).norm(), 0.5 * spacing);  // from 0.3
}

}  // namespace
}  // namespace gsph::gaussian
