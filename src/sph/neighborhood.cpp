#include "sph/neighborhood.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/discarding_resize.h"
#include "core/errors.h"
#include "sph/radius_filter.h"

namespace gsph::sph {

namespace {
// A dense grid is used while it has at most this many cells per point (beyond, e.g. with a far
// outlier stretching the bounding box, the hash keeps memory proportional to the points).
constexpr double kMaxDenseCellsPerPoint = 4;
constexpr double kMinDenseCells = 4096;
}  // namespace

void UniformGrid::build(std::span<const Vec3> points, double cell_size_m) {
  GSPH_CHECK(cell_size_m > 0, "cell size is the support radius, validated positive");
  GSPH_CHECK(points.size() < std::numeric_limits<Index>::max(), "indices are 32-bit (core/types.h)");
  block_occupied_.clear();
  cell_size_ = cell_size_m;
  inverse_cell_size_ = 1 / cell_size_m;
  const std::size_t n = points.size();
  std::int64_t lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      const std::int64_t c = cell_coordinate(points[i][d]);
      lo[d] = i == 0 ? c : std::min(lo[d], c);
      hi[d] = i == 0 ? c : std::max(hi[d], c);
    }
  double dense_cells = 1;
  for (int d = 0; d < 3; ++d) dense_cells *= static_cast<double>(hi[d] - lo[d] + 1);
  dense_ = n > 0 && dense_cells <= std::max(kMinDenseCells, kMaxDenseCellsPerPoint * static_cast<double>(n));
  if (dense_) {
    for (int d = 0; d < 3; ++d) {
      cell_min_[d] = lo[d];
      cell_count_[d] = hi[d] - lo[d] + 1;
    }
    bucket_count_ = static_cast<std::size_t>(dense_cells);
  } else {
    // About two buckets per point keeps collisions rare; at least one bucket.
    bucket_count_ = std::max<std::size_t>(1, 2 * n + 1);
  }
  point_bucket_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = points[i];
    const std::int64_t cx = cell_coordinate(x.x()), cy = cell_coordinate(x.y()),
                       cz = cell_coordinate(x.z());
    point_bucket_[i] = static_cast<std::uint32_t>(
        dense_ ? dense_cell(cx - cell_min_[0], cy - cell_min_[1], cz - cell_min_[2])
               : bucket_of(cx, cy, cz));
  }
  bucket_start_.assign(bucket_count_ + 1, 0);
  for (std::uint32_t b : point_bucket_) ++bucket_start_[b + 1];
  std::partial_sum(bucket_start_.begin(), bucket_start_.end(), bucket_start_.begin());
  sorted_points_.resize(n);
  sorted_positions_.resize(n);
  // Placing in index order keeps each bucket sorted by index; the cursor is the bucket start,
  // moved on and restored afterwards (bucket_start_[b] ends at the start of bucket b + 1).
  for (std::size_t i = 0; i < n; ++i) sorted_points_[bucket_start_[point_bucket_[i]]++] = static_cast<Index>(i);
  for (std::size_t b = bucket_count_; b > 0; --b) bucket_start_[b] = bucket_start_[b - 1];
  bucket_start_[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::size_t s = 0; s < n; ++s) sorted_positions_[s] = points[sorted_points_[s]];
}

void UniformGrid::mark_occupied_blocks() {
  block_occupied_.clear();
  if (!dense_) return;
  block_occupied_.assign(bucket_count_, 0);
  // A non-empty cell's points are in the block of each of its (up to) 27 neighbour cells.
  auto first = [](std::int64_t c) { return std::max<std::int64_t>(c - 1, 0); };
  auto last = [&](std::int64_t c, int d) { return std::min(c + 1, cell_count_[d] - 1); };
  for (std::int64_t z = 0; z < cell_count_[2]; ++z)
    for (std::int64_t y = 0; y < cell_count_[1]; ++y)
      for (std::int64_t x = 0; x < cell_count_[0]; ++x) {
        const std::size_t cell = dense_cell(x, y, z);
        if (bucket_start_[cell] == bucket_start_[cell + 1]) continue;
        for (std::int64_t bz = first(z); bz <= last(z, 2); ++bz)
          for (std::int64_t by = first(y); by <= last(y, 1); ++by)
            for (std::int64_t bx = first(x); bx <= last(x, 0); ++bx)
              block_occupied_[dense_cell(bx, by, bz)] = 1;
      }
}

NeighborList find_neighbors(const UniformGrid& grid, std::span<const Vec3> grid_points,
                            std::span<const Vec3> queries, double radius_m,
                            bool exclude_same_index) {
  GSPH_CHECK(grid_points.size() == grid.point_count(), "the grid was built from grid_points");
  NeighborList list;
  NeighborSearchScratch scratch;
  find_neighbors(list, scratch, grid, queries, radius_m, exclude_same_index);
  return list;
}

void find_neighbors(NeighborList& list, NeighborSearchScratch& scratch, const UniformGrid& grid,
                    std::span<const Vec3> queries, double radius_m, bool exclude_same_index) {
  GSPH_CHECK(radius_m <= grid.cell_size_m() * (1 + 1e-12),
             "the 27-cell stencil covers only radii up to the cell size");
  const double radius2 = radius_m * radius_m;
  const std::size_t n = queries.size();
  const std::span<const Index> grid_index = grid.sorted_indices();
  const std::span<const Vec3> grid_position = grid.sorted_positions();
  // The previous list of the same queries tells each thread how much its buffer will hold.
  const bool has_previous = list.offsets.size() == n + 1;
  const std::size_t previous_total = has_previous ? list.offsets[n] : 0;
  list.offsets.resize(n + 1);
  // Fills the lists of queries [begin, end) into `out` (counts into offsets) and returns how many
  // entries it wrote; `out` is sized beforehand for `expected` entries.
  auto fill_block = [&](IndexBuffer& out, std::size_t begin, std::size_t end,
                        std::size_t expected) {
    resize_discarding(out, expected);
    out.resize(out.capacity());  // the headroom too (not written: UninitializedAllocator)
    std::size_t count = 0;
    const Vec3* position = grid_position.data();
    const Index* index = grid_index.data();
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 xi = queries[i];
      // Index max is never a point (the grid checks the count), so nothing is skipped then.
      const Index skipped =
          exclude_same_index ? static_cast<Index>(i) : std::numeric_limits<Index>::max();
      const std::size_t first = count;
      grid.for_each_candidate_run(xi, [&](Index run_begin, Index run_end) {
        const std::size_t run = run_end - run_begin;
        if (count + run > out.size()) {  // doubling: this runs inside the query loop
          resize_keeping(out, count, std::max(count + run, 2 * count));
          out.resize(out.capacity());
        }
        count += keep_within_radius(position + run_begin, index + run_begin, run, xi, radius2,
                                    skipped, out.data() + count);
      });
      list.offsets[i + 1] = static_cast<Index>(count - first);
    }
    return count;
  };
  // One pass: each thread fills the lists of its static block of queries, then the blocks are
  // placed in block order. Thread 0's block starts the list, so it is written in place (sized for
  // the whole previous list); the others go through their own buffers and are copied behind it.
  // Each list is in candidate order (the grid's runs, each by index), which depends only on the
  // points, so the result is independent of the thread count. The lists are not sorted by index:
  // no reader needs the order, and the insertion sort was 2.6 % of a run's instructions and about
  // a tenth of the search's time (its shifts mispredict).
#pragma omp parallel
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    scratch.thread_indices.resize(std::max(scratch.thread_indices.size(), threads));
    const std::size_t begin = n * t / threads, end = n * (t + 1) / threads;
    const std::size_t previous_count = has_previous ? list.offsets[end] - list.offsets[begin] : 0;
#pragma omp barrier
    IndexBuffer& out = t == 0 ? list.indices : scratch.thread_indices[t];
    const std::size_t count = fill_block(out, begin, end, t == 0 ? previous_total : previous_count);
#pragma omp barrier
#pragma omp single
    {
      list.offsets[0] = 0;
      std::uint64_t total = 0;
      for (std::size_t i = 0; i < n; ++i) {
        total += list.offsets[i + 1];
        list.offsets[i + 1] = static_cast<Index>(total);
      }
      // About 35 pairs per particle at h = 4r: the limit is ~1e8 particles.
      GSPH_CHECK(total < std::numeric_limits<Index>::max(), "pair count fits the 32-bit offsets");
      // Thread 0's entries (its block ends at query n / threads) stay.
      resize_keeping(list.indices, list.offsets[n / threads], total);
    }
    if (t > 0) {
      std::copy(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(count),
                list.indices.begin() + list.offsets[begin]);
      out.resize(count);
    }
    // A buffer that grew by doubling holds up to twice its size for the rest of the run.
#pragma omp barrier
    trim_capacity(out);
  }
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
  find_neighbors(neighborhood.fluid, neighborhood.fluid_scratch, neighborhood.fluid_grid,
                 fluid_positions, support_radius_m, true);
  if (boundary_grid != nullptr && !boundary_positions.empty()) {
    GSPH_CHECK(boundary_grid->point_count() == boundary_positions.size(),
               "the boundary grid was built from boundary_positions");
    find_neighbors(neighborhood.boundary, neighborhood.boundary_scratch, *boundary_grid,
                   fluid_positions, support_radius_m, false);
  } else {
    neighborhood.boundary.offsets.assign(fluid_positions.size() + 1, 0);
    neighborhood.boundary.indices.clear();
  }
}

}  // namespace gsph::sph
