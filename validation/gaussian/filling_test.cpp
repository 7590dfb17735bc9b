// Pins the pieces of the internal filling (src/gaussian/prepare, smoothed_opacity,
// exterior_flood_fill, surface_subsampling, filling): transforms, the field against a brute-force
// evaluation, the flood fill on a hand-made band, the subsampling rules and the seed attributes.
#include <gtest/gtest.h>

#include <random>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "gaussian/exterior_flood_fill.h"
#include "gaussian/filling.h"
#include "gaussian/prepare.h"
#include "gaussian/smoothed_opacity.h"
#include "gaussian/surface_subsampling.h"
#include "validation/filling_shapes.h"

namespace gsph::gaussian {
namespace {

ParticleSet two_gaussians() {
  ParticleSet s;
  s.resize(3);
  s.position_m = {Vec3(1, 2, 3), Vec3(3, 2, 3), Vec3(2, 6, 3)};
  s.covariance_m2[0] = Vec3(4, 1, 0.25).asDiagonal();
  s.opacity = {0.5, 0.9, 0.01};
  return s;
}

TEST(Prepare, CullsNormalisesAndTransformsCovariance) {
  PrepareSettings settings;
  settings.rotation_axis = Vec3(0, 0, 1);
  settings.rotation_angle_deg = 90;
  settings.longest_side_m = 1.0;
  PrepareReport report;
  const ParticleSet out = prepare_scene(two_gaussians(), settings, &report);
  ASSERT_EQ(out.size(), 2u);  // opacity 0.01 < 0.02 dropped
  EXPECT_EQ(report.dropped_low_opacity, 1u);
  // Rotated by 90 deg about z: (1,2,3) -> (-2,1,3), (3,2,3) -> (-2,3,3); longest side 2 -> scale 0.5.
  EXPECT_DOUBLE_EQ(report.scale, 0.5);
  Vec3 lo, hi;
  bounding_box(out, lo, hi);
  // Round-off of one rotation and one scaling of O(1) numbers: a few ulps.
  EXPECT_NEAR((hi - lo).maxCoeff(), 1.0, 1e-14);
  EXPECT_NEAR((0.5 * (lo + hi)).norm(), 0.0, 1e-14);
  // Sigma' = s^2 R Sigma R^T: the x variance 4 becomes the y variance 0.25 * 4 = 1.
  const Mat3 expected = Vec3(0.25 * 1, 0.25 * 4, 0.25 * 0.25).asDiagonal();
  EXPECT_LT((out.covariance_m2[0] - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Prepare, RefusesCullingEverything) {
  PrepareSettings settings;
  settings.min_opacity = 0.95;
  EXPECT_THROW(prepare_scene(two_gaussians(), settings), InputError);
}

TEST(SmoothedOpacity, MatchesBruteForceFormula) {
  const validation::TestShape shape = validation::sphere_shell(1.0, 0.05);
  const PointKdTree tree(shape.surface.position_m);
  SmoothedOpacityParameters p{8, 0.3, 0.025};
  std::vector<Vec3> queries;
  for (int n = 0; n < 200; ++n) queries.push_back(Vec3(0.013 * n - 1.3, 0.002 * n, 0.37));
  const std::vector<double> field = smoothed_opacity(tree, shape.surface.opacity, queries, p);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    std::vector<std::pair<double, Index>> all;
    for (std::size_t i = 0; i < shape.surface.size(); ++i)
      all.push_back({(shape.surface.position_m[i] - queries[q]).squaredNorm(), Index(i)});
    std::sort(all.begin(), all.end());
    double num = 0, den = 0;
    for (int k = 0; k < 8; ++k) {
      if (all[k].first > p.neighbor_radius_m * p.neighbor_radius_m) break;
      const double w = std::exp(-all[k].first / (2 * p.sigma_m * p.sigma_m));
      num += w * shape.surface.opacity[all[k].second];
      den += w;
    }
    // Where the direct weights underflow (far from the surface) the relative-weight form still
    // gives the nearest opacity; compare only where the direct form is defined.
    if (den > 1e-280) {
      EXPECT_NEAR(field[q], num / den, 1e-12) << q;  // a ratio of 8 sums: ~1e-15
    }
    if (all[0].first > p.neighbor_radius_m * p.neighbor_radius_m) {
      EXPECT_EQ(field[q], 0.0);
    }
  }
}

TEST(ExteriorFloodFill, HollowCubeEnclosesItsInside) {
  CenteredLattice grid;
  grid.lower = {-5, -5, -5};
  grid.upper = {5, 5, 5};
  std::vector<std::uint8_t> band(grid.point_count(), 0);
  for (std::size_t n = 0; n < band.size(); ++n) {
    const auto [i, j, k] = grid.indices(n);
    band[n] = std::max({std::abs(i), std::abs(j), std::abs(k)}) == 3;  // a closed cube wall
  }
  std::vector<NodeRegion> region = classify_nodes(grid, band);
  std::size_t enclosed = std::count(region.begin(), region.end(), NodeRegion::enclosed);
  EXPECT_EQ(enclosed, 5u * 5u * 5u);
  band[grid.linear(3, 0, 0)] = 0;  // one hole in the wall: the inside leaks
  region = classify_nodes(grid, band);
  enclosed = std::count(region.begin(), region.end(), NodeRegion::enclosed);
  EXPECT_EQ(enclosed, 0u);
}

TEST(SurfaceSubsampling, OnePerCellKeepsTheMostOpaque) {
  ParticleSet s;
  s.resize(4);
  s.position_m = {Vec3(0.01, 0, 0), Vec3(-0.02, 0.03, 0), Vec3(0.2, 0, 0), Vec3(0.04, 0, 0)};
  s.opacity = {0.3, 0.8, 0.5, 0.8};
  CenteredLattice lattice;
  lattice.spacing_m = 0.1;
  const std::vector<Index> kept = keep_most_opaque_per_cell(s, lattice);
  // Cell 0 holds 0, 1, 3 (1 and 3 tie at 0.8: the lower index wins); cell 2 holds 2.
  EXPECT_EQ(kept, (std::vector<Index>{1, 2}));
}

TEST(SurfaceSubsampling, RandomFractionIsSeededAndNearTheFraction) {
  const std::vector<Index> a = keep_random_fraction(100000, 0.4, 7);
  EXPECT_EQ(a, keep_random_fraction(100000, 0.4, 7));
  EXPECT_NE(a, keep_random_fraction(100000, 0.4, 8));
  // Binomial(1e5, 0.4): standard deviation 155; 5 sigma.
  EXPECT_NEAR(double(a.size()), 40000.0, 5 * 155.0);
}

TEST(Filling, SeedsCopyTheirNearestSurfaceGaussianAndAreIsotropic) {
  const validation::TestShape shape = validation::sphere_shell(0.5, 0.02);
  const double r = 0.02;
  FillReport report;
  FillingSettings settings;
  settings.seed_appearance = SeedAppearance::nearest;
  const ParticleSet out = fill_scene(shape.surface, settings, r, &report);
  ASSERT_GT(report.seeded, 0u);
  EXPECT_EQ(out.size(), report.surface_kept + report.seeded);
  const PointKdTree tree(shape.surface.position_m);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out.seeded[i]) {
      EXPECT_LT(out.id[i], shape.surface.size());
      EXPECT_EQ(out.covariance_m2[i], shape.surface.covariance_m2[out.id[i]]);  // trained Sigma kept
      continue;
    }
    EXPECT_EQ(out.covariance_m2[i], (r * r * Mat3::Identity()).eval());  // Sigma0 = r_iso^2 I
    const Index src = tree.nearest_one(out.position_m[i]).index;
    EXPECT_EQ(out.opacity[i], shape.surface.opacity[src]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out.sh_coefficients[3 * i + c], shape.surface.sh_coefficients[3 * src + c]);
    EXPECT_GE(out.id[i], shape.surface.size());
  }
}

// outer_mean: a seed's SH and opacity are the opacity-weighted mean over its k nearest outer
// Gaussians; dark, faint Gaussians buried inside the shell (a trained scene's interior) colour
// no seed, while the nearest rule hands their colour to the seeds around them.
TEST(Filling, SeedsTakeTheOpacityWeightedMeanOfTheNearestOuterGaussians) {
  validation::TestShape shape = validation::sphere_shell(0.5, 0.02);
  const std::size_t shell = shape.surface.size();
  for (std::size_t i = 0; i < shell; ++i) {  // a colour gradient and varied opacities over the shell
    shape.surface.opacity[i] = 0.3 + 0.6 * double(i % 7) / 6;
    shape.surface.sh_coefficients[3 * i] = float(shape.surface.position_m[i].x());
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < 400; ++k) {  // buried: well inside the shell, dark and faint
    Vec3 x;
    do x = Vec3(unit(rng), unit(rng), unit(rng)) * 0.35; while (x.norm() > 0.35);
    const std::size_t i = shape.surface.size();
    shape.surface.append_from(shape.surface, 0);
    shape.surface.position_m[i] = x;
    shape.surface.opacity[i] = 0.05;
    for (int c = 0; c < 3; ++c) shape.surface.sh_coefficients[3 * i + c] = -1.7f;
    shape.surface.id[i] = Index(i);
  }
  const double r = 0.02;
  FillingSettings settings;
  FillReport report;
  const ParticleSet out = fill_scene(shape.surface, settings, r, &report);
  ASSERT_EQ(report.buried_dropped, 400u);
  std::vector<Vec3> shell_points(shape.surface.position_m.begin(), shape.surface.position_m.begin() + shell);
  const PointKdTree tree(shell_points);
  std::size_t seeds = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out.seeded[i]) continue;
    ++seeds;
    std::vector<Neighbor> near;
    tree.nearest(out.position_m[i], std::size_t(settings.k_neighbors), near);
    double w = 0, wo = 0, c0 = 0;
    for (const Neighbor& n : near) {
      const double o = shape.surface.opacity[n.index];
      w += o;
      wo += o * o;
      c0 += o * shape.surface.sh_coefficients[3 * n.index];
    }
    EXPECT_NEAR(out.opacity[i], wo / w, 1e-12);
    EXPECT_NEAR(out.sh_coefficients[3 * i], c0 / w, 1e-6);  // stored as float
    EXPECT_GT(out.sh_coefficients[3 * i + 1], -1.0f) << "a buried Gaussian's colour";
  }
  EXPECT_GT(seeds, 1000u);
  settings.seed_appearance = SeedAppearance::nearest;
  const ParticleSet nearest = fill_scene(shape.surface, settings, r, &report);
  std::size_t dark = 0;
  for (std::size_t i = 0; i < nearest.size(); ++i) dark += nearest.seeded[i] && nearest.sh_coefficients[3 * i + 1] < -1.0f;
  EXPECT_GT(dark, 100u) << "the nearest rule copies buried colours";
}

TEST(Filling, NoneModeKeepsOnlyTheSubsampledSurface) {
  const validation::TestShape shape = validation::box_shell(Vec3(0.3, 0.2, 0.1), 0.01);
  FillingSettings s;
  s.mode = FillMode::none;
  s.subsampling = SurfaceSubsampling::none;
  const ParticleSet out = fill_scene(shape.surface, s, 0.01);
  EXPECT_EQ(out.size(), shape.surface.size());
  EXPECT_TRUE(std::none_of(out.seeded.begin(), out.seeded.end(), [](auto f) { return f != 0; }));
}

TEST(Filling, SolidRefusesAnOddGridFactor) {
  const validation::TestShape shape = validation::sphere_shell(0.5, 0.05);
  FillingSettings s;
  s.grid_spacing_factor = 3;
  EXPECT_THROW(fill_scene(shape.surface, s, 0.05), InputError);
}

}  // namespace
}  // namespace gsph::gaussian
