// Pins the neighbour search: the grid lists equal brute force on random, clustered and lattice sets
// (points on cell borders, negative coordinates, far outliers), in a fixed order for any thread
// count, and the dense and hashed grid layouts give the same sets.
#include "sph/neighborhood.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "sph/kernels.h"

namespace gsph::sph {
namespace {

std::vector<std::vector<Index>> brute_force(std::span<const Vec3> points, std::span<const Vec3> queries,
                                            double radius, bool exclude_same) {
  std::vector<std::vector<Index>> result(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (exclude_same && i == j) continue;
      if ((queries[i] - points[j]).squaredNorm() < radius * radius) result[i].push_back(j);
    }
  return result;
}

// The lists are in the grid's candidate order, not by index: compare them as sorted sets (the
// brute-force lists are sorted, so a duplicate entry also fails).
std::vector<Index> sorted_list(const NeighborList& list, std::size_t i) {
  std::vector<Index> found(list.of(i).begin(), list.of(i).end());
  std::sort(found.begin(), found.end());
  return found;
}

void expect_equal_to_brute_force(const std::vector<Vec3>& points, double radius) {
  UniformGrid grid;
  grid.build(points, radius);
  const NeighborList list = find_neighbors(grid, points, points, radius, true);
  const auto expected = brute_force(points, points, radius, true);
  ASSERT_EQ(list.query_count(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(sorted_list(list, i), expected[i]) << "particle " << i;
  }
}

std::vector<Vec3> random_points(std::size_t n, double extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = Vec3(u(rng), u(rng), u(rng));
  return p;
}

TEST(Neighborhood, RandomSetEqualsBruteForce) {
  expect_equal_to_brute_force(random_points(3000, 0.5, 1), 0.08);
}

// A list rebuilt in place sizes its buffers from the previous one (find_neighbors): the lists stay
// exact when the new set has several times the pairs (buffers grow) and far fewer (they shrink).
TEST(Neighborhood, RebuildingWithMoreOrFewerPairsEqualsBruteForce) {
  NeighborList list;
  NeighborSearchScratch scratch;
  for (const double extent : {0.5, 0.2, 0.5}) {  // 0.2: about 16x the pairs of 0.5
    const std::vector<Vec3> points = random_points(3000, extent, 7);
    const double radius = 0.08;
    UniformGrid grid;
    grid.build(points, radius);
    find_neighbors(list, scratch, grid, points, radius, true);
    const auto expected = brute_force(points, points, radius, true);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(sorted_list(list, i), expected[i]) << "extent " << extent << ", particle " << i;
    }
  }
}

TEST(Neighborhood, ClusteredSetWithOutliersEqualsBruteForce) {
  std::mt19937 rng(2);
  std::normal_distribution<double> cluster(0.0, 0.02);
  std::vector<Vec3> p;
  for (int c = 0; c < 5; ++c) {
    const Vec3 centre(0.3 * c - 0.6, -0.1 * c, 0.05 * c);
    for (int k = 0; k < 400; ++k) p.push_back(centre + Vec3(cluster(rng), cluster(rng), cluster(rng)));
  }
  p.push_back(Vec3(1e6, -1e6, 3e5));  // far outliers: the hashed grid needs no domain
  p.push_back(Vec3(1e6 + 0.01, -1e6, 3e5));
  p.push_back(Vec3(-4e7, 2e7, -1e7));
  expect_equal_to_brute_force(p, 0.03);
}

TEST(Neighborhood, LatticeOnCellBordersEqualsBruteForce) {
  // Spacing h/2 with the origin on a cell border: many points sit exactly on cell faces, and pairs
  // exactly h apart must be excluded (|x_i - x_j| < h).
  const double h = 0.04;
  std::vector<Vec3> p;
  for (int a = -6; a < 6; ++a)
    for (int b = -6; b < 6; ++b)
      for (int c = -6; c < 6; ++c) p.push_back(Vec3(a, b, c) * (h / 2));
  expect_equal_to_brute_force(p, h);
}

TEST(Neighborhood, DenseAndHashedGridsGiveTheSameSets) {
  // A far outlier stretches the bounding box beyond the dense grid's cell budget, so the same
  // points (plus the outlier, which has no neighbours) are searched through the spatial hash.
  const auto dense_points = random_points(4000, 0.3, 8);
  auto hashed_points = dense_points;
  hashed_points.push_back(Vec3(1e5, 1e5, 1e5));
  const double h = 0.05;
  UniformGrid dense, hashed;
  dense.build(dense_points, h);
  hashed.build(hashed_points, h);
  const NeighborList a = find_neighbors(dense, dense_points, dense_points, h, true);
  const NeighborList b = find_neighbors(hashed, hashed_points, hashed_points, h, true);
  ASSERT_EQ(b.query_count(), a.query_count() + 1);
  EXPECT_EQ(b.count(static_cast<Index>(dense_points.size())), 0u);
  for (std::size_t i = 0; i < dense_points.size(); ++i)
    ASSERT_EQ(sorted_list(a, i), sorted_list(b, i)) << "particle " << i;
}

// A boundary-like grid (points on the faces of a box) with its occupied blocks marked: queries
// inside the box far from the faces, near them, and outside the grid's cells give the brute-force
// lists, and the marks change no list.
TEST(Neighborhood, MarkedOccupiedBlocksGiveTheSameLists) {
  std::vector<Vec3> faces;
  for (int u = 0; u <= 40; ++u)
    for (int v = 0; v <= 40; ++v) {
      const double a = -1 + u / 20.0, b = -1 + v / 20.0;
      for (const double side : {-1.0, 1.0}) {
        faces.emplace_back(side, a, b);
        faces.emplace_back(a, side, b);
        faces.emplace_back(a, b, side);
      }
    }
  const double radius = 0.12;
  auto queries = random_points(3000, 1.3, 5);  // some outside the box and the grid
  UniformGrid plain, marked;
  plain.build(faces, radius);
  marked.build(faces, radius);
  marked.mark_occupied_blocks();
  const NeighborList a = find_neighbors(plain, faces, queries, radius, false);
  const NeighborList b = find_neighbors(marked, faces, queries, radius, false);
  const auto expected = brute_force(faces, queries, radius, false);
  std::size_t empty = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(sorted_list(a, i), expected[i]) << "query " << i;
    // The marks only skip empty blocks: same runs, so the same order too.
    ASSERT_EQ(std::vector<Index>(b.of(i).begin(), b.of(i).end()),
              std::vector<Index>(a.of(i).begin(), a.of(i).end())) << "query " << i;
    empty += expected[i].empty();
  }
  // Many queries have no face within reach, most of them in cells whose block is unmarked.
  EXPECT_GT(empty, queries.size() / 4);
}

TEST(Neighborhood, BoundaryQueryEqualsBruteForce) {
  const auto fluid = random_points(1000, 0.3, 3);
  const auto boundary = random_points(800, 0.35, 4);
  UniformGrid grid;
  grid.build(boundary, 0.07);
  const NeighborList list = find_neighbors(grid, boundary, fluid, 0.07, false);
  const auto expected = brute_force(boundary, fluid, 0.07, false);
  for (std::size_t i = 0; i < fluid.size(); ++i)
    EXPECT_EQ(sorted_list(list, i), expected[i]);
}

TEST(Neighborhood, SpatialOrderIsAPermutation) {
  const auto p = random_points(5000, 1.0, 5);
  std::vector<Index> order = spatial_order(p, 0.05);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
}

TEST(Neighborhood, SpatialOrderImprovesLocality) {
  // After reordering, neighbours sit closer in memory: mean |i - j| over pairs must shrink.
  auto p = random_points(20000, 1.0, 6);
  const double h = 0.06;
  auto mean_index_distance = [&](const std::vector<Vec3>& pts) {
    UniformGrid grid;
    grid.build(pts, h);
    const NeighborList list = find_neighbors(grid, pts, pts, h, true);
    double sum = 0;
    for (Index i = 0; i < pts.size(); ++i)
      for_each_neighbor(i, list, [&](Index j) { sum += std::abs(double(i) - double(j)); });
    return sum / list.indices.size();
  };
  const double before = mean_index_distance(p);
  const auto order = spatial_order(p, h);
  std::vector<Vec3> sorted(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) sorted[i] = p[order[i]];
  const double after = mean_index_distance(sorted);
  // Random order gives ~n/3; a Z-curve over ~33^3 cells gives a few hundred. 10x is a safe margin.
  EXPECT_LT(after * 10, before);
}

TEST(Determinism, ListsAndDensityBitwiseEqualForOneAndTwoThreads) {
  const auto p = random_points(20000, 0.4, 7);
  const double h = 0.04;
  const Kernel kernel(KernelType::cubic_spline, h);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    Neighborhood nb;
    update_neighbors(nb, p, nullptr, {}, h);
    std::vector<double> density(p.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) {
      double rho = kernel.value_at_zero();
      for_each_neighbor(i, nb.fluid, [&](Index j) { rho += kernel.value((p[i] - p[j]).norm()); });
      density[i] = rho;
    }
    return std::make_pair(nb.fluid.indices, density);
  };
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one.first, two.first);
  ASSERT_EQ(one.second.size(), two.second.size());
  for (std::size_t i = 0; i < one.second.size(); ++i)
    ASSERT_EQ(std::memcmp(&one.second[i], &two.second[i], sizeof(double)), 0) << i;
}

}  // namespace
}  // namespace gsph::sph
