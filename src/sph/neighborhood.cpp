#include "sph/neighborhood.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.h"

namespace gsph::sph {

void UniformGrid::build(std::span<const Vec3> points, double cell_size_m) {
  GSPH_CHECK(cell_size_m > 0, "cell size is the support radius, validated positive");
  cell_size_ = cell_size_m;
  // About two buckets per point keeps collisions rare; at least one bucket.
  bucket_count_ = std::max<std::size_t>(1, 2 * points.size() + 1);
  std::vector<std::size_t> bucket(points.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& x = points[i];
    bucket[i] = bucket_of(static_cast<std::int64_t>(std::floor(x.x() / cell_size_)),
                          static_cast<std::int64_t>(std::floor(x.y() / cell_size_)),
                          static_cast<std::int64_t>(std::floor(x.z() / cell_size_)));
  }
  bucket_start_.assign(bucket_count_ + 1, 0);
  for (std::size_t b : bucket) ++bucket_start_[b + 1];
  std::partial_sum(bucket_start_.begin(), bucket_start_.end(), bucket_start_.begin());
  std::vector<Index> cursor(bucket_start_.begin(), bucket_start_.end() - 1);
  sorted_points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    sorted_points_[cursor[bucket[i]]++] = static_cast<Index>(i);
}

NeighborList find_neighbors(const UniformGrid& grid, std::span<const Vec3> grid_points,
                            std::span<const Vec3> queries, double radius_m,
                            bool exclude_same_index) {
  GSPH_CHECK(radius_m <= grid.cell_size_m() * (1 + 1e-12),
             "the 27-cell stencil covers only radii up to the cell size");
  const double radius2 = radius_m * radius_m;
  const std::size_t n = queries.size();
  NeighborList list;
  list.offsets.assign(n + 1, 0);
  auto visit = [&](std::size_t i, auto&& emit) {
    const Vec3& xi = queries[i];
    grid.for_each_candidate(xi, [&](Index j) {
      if (exclude_same_index && j == i) return;
      if ((xi - grid_points[j]).squaredNorm() < radius2) emit(j);
    });
  };
  // Two passes (count, then fill) keep the list order independent of the thread count.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Index count = 0;
    visit(i, [&](Index) { ++count; });
    list.offsets[i + 1] = count;
  }
  std::partial_sum(list.offsets.begin(), list.offsets.end(), list.offsets.begin());
  list.indices.resize(list.offsets[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Index* out = list.indices.data() + list.offsets[i];
    visit(i, [&](Index j) { *out++ = j; });
    // Sorting by index fixes the order whatever the bucket layout (hash table size, collisions).
    std::sort(list.indices.begin() + list.offsets[i], list.indices.begin() + list.offsets[i + 1]);
  }
  return list;
}

namespace {
// Spreads the low 21 bits of v so that two zero bits separate each (Morton encoding).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::vector<Index> spatial_order(std::span<const Vec3> points, double cell_size_m) {
  std::vector<Index> order(points.size());
  std::iota(order.begin(), order.end(), Index{0});
  if (points.empty()) return order;
  Vec3 lo = points[0];
  for (const Vec3& x : points) lo = lo.cwiseMin(x);
  std::vector<std::uint64_t> key(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Cells beyond 2^21 from the minimum wrap: locality degrades, correctness does not.
    const Vec3 c = ((points[i] - lo) / cell_size_m).array().floor();
    key[i] = spread_bits(static_cast<std::uint64_t>(c.x())) |
             spread_bits(static_cast<std::uint64_t>(c.y())) << 1 |
             spread_bits(static_cast<std::uint64_t>(c.z())) << 2;
  }
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });
  return order;
}

void update_neighbors(Neighborhood& neighborhood, std::span<const Vec3> fluid_positions,
                      const UniformGrid* boundary_grid, std::span<const Vec3> boundary_positions,
                      double support_radius_m) {
  neighborhood.fluid_grid.build(fluid_positions, support_radius_m);
  neighborhood.fluid = find_neighbors(neighborhood.fluid_grid, fluid_positions, fluid_positions,
                                      support_radius_m, true);
  if (boundary_grid != nullptr && !boundary_positions.empty()) {
    neighborhood.boundary = find_neighbors(*boundary_grid, boundary_positions, fluid_positions,
                                           support_radius_m, false);
  } else {
    neighborhood.boundary.offsets.assign(fluid_positions.size() + 1, 0);
    neighborhood.boundary.indices.clear();
  }
}

}  // namespace gsph::sph
