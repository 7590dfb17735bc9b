// Fixed-radius neighbour search: a hashed uniform grid (cell size = radius) built by a counting
// sort, and compressed (CSR) neighbour lists in a fixed order, so that every gather over them is
// bitwise deterministic for any thread count. Works for points anywhere (no fixed domain).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "core/uninitialized_allocator.h"

namespace gsph::sph {

// Index storage of the neighbour search. Its elements are written before they are read, so
// resizing leaves them uninitialised (no zero-fill of a buffer that is about to be overwritten).
using IndexBuffer = std::vector<Index, UninitializedAllocator<Index>>;

// Compressed neighbour lists: the neighbours of query i are indices[offsets[i] .. offsets[i+1]).
struct NeighborList {
  std::vector<Index> offsets;  // [n_queries + 1]
  IndexBuffer indices;         // [total pairs], into the searched point set

  std::size_t query_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  Index count(Index i) const { return offsets[i + 1] - offsets[i]; }
  std::span<const Index> of(Index i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
};

// Calls fn(j) for every neighbour j of i, in the list's fixed order.
template <class Fn>
inline void for_each_neighbor(Index i, const NeighborList& list, Fn&& fn) {
  const Index end = list.offsets[i + 1];
  for (Index k = list.offsets[i]; k < end; ++k) fn(list.indices[k]);
}

// A uniform grid over a point set, stored as points sorted by cell (counting sort, stable) with a
// copy of their positions in that order, so that a query streams through contiguous memory.
// Dense cell indexing over the points' bounding box when it has at most a few cells per point
// (the usual case: fluid in a container); otherwise a spatial hash (points anywhere, e.g. far
// outliers), where collisions only add candidates, which the distance test removes.
class UniformGrid {
 public:
  void build(std::span<const Vec3> points, double cell_size_m);

  double cell_size_m() const { return cell_size_; }
  std::size_t point_count() const { return sorted_points_.size(); }
  // Point indices and positions in grid order ([point_count]).
  std::span<const Index> sorted_indices() const { return sorted_points_; }
  std::span<const Vec3> sorted_positions() const { return sorted_positions_; }

  // For a grid queried many times after one build (static boundary particles): records for every
  // dense cell whether its 27-cell block holds any point, so that a query there with none returns
  // at once instead of walking nine empty rows. No effect on a hashed grid; build() clears it.
  void mark_occupied_blocks();

  // Calls fn(begin, end) for runs [begin, end) of grid-order slots that together hold every point
  // within one cell size of x (of the 27 cells around x; a dense grid leaves out the parts of them
  // that lie wholly farther), each slot at most once, in a fixed order.
  template <class Fn>
  void for_each_candidate_run(const Vec3& x, Fn&& fn) const;

  // Calls fn(j) for every point j of the candidate runs around x (see above).
  template <class Fn>
  void for_each_candidate(const Vec3& x, Fn&& fn) const {
    for_each_candidate_run(x, [&](Index begin, Index end) {
      for (Index s = begin; s < end; ++s) fn(sorted_points_[s]);
    });
  }

 private:
  // floor(x / cell size), as a product: a division per coordinate was 8 % of the search's own
  // time. Rounding is monotone in x, which is all the stencil needs (a point no farther than a
  // bound gets a cell no farther than the bound's). std::floor is a library call on the x86-64
  // baseline (no SSE4.1 round): truncate, then step down for negative fractions.
  std::int64_t cell_coordinate(double x) const {
    const double c = x * inverse_cell_size_;
    const auto truncated = static_cast<std::int64_t>(c);
    return truncated - (c < static_cast<double>(truncated) ? 1 : 0);
  }
  std::size_t bucket_of(std::int64_t cx, std::int64_t cy, std::int64_t cz) const;
  // Dense: the bucket of the cell at offsets (kx, ky, kz) from cell_min_, x fastest.
  std::size_t dense_cell(std::int64_t kx, std::int64_t ky, std::int64_t kz) const {
    return static_cast<std::size_t>((kz * cell_count_[1] + ky) * cell_count_[0] + kx);
  }

  double cell_size_ = 0;
  double inverse_cell_size_ = 0;
  bool dense_ = false;
  std::int64_t cell_min_[3] = {0, 0, 0};    // dense: cell coordinates of the box's first cell
  std::int64_t cell_count_[3] = {0, 0, 0};  // dense: cells per axis (x fastest)
  std::size_t bucket_count_ = 0;            // dense: product of cell_count_; hashed: table size
  std::vector<Index> bucket_start_;         // [bucket_count + 1]
  std::vector<Index> sorted_points_;        // point indices ordered by bucket, then by index
  std::vector<Vec3> sorted_positions_;      // positions in the order of sorted_points_
  std::vector<std::uint32_t> point_bucket_; // build scratch, kept to avoid reallocation
  std::vector<std::uint8_t> block_occupied_; // [bucket_count] or empty, see mark_occupied_blocks
};

// Buffers of the list construction for threads 1, 2, ... (thread 0 writes into the list itself),
// kept between calls to avoid reallocation. Each is sized from the previous list built with it,
// so one scratch should serve one list.
struct NeighborSearchScratch {
  std::vector<IndexBuffer> thread_indices;
};

// Neighbours within `radius_m` (|x_i - x_j| < radius) of every query among the grid's points.
// If `exclude_same_index`, j == i is skipped (queries and grid points are the same set).
// `grid_points` are the points the grid was built from (their count is checked).
NeighborList find_neighbors(const UniformGrid& grid, std::span<const Vec3> grid_points,
                            std::span<const Vec3> queries, double radius_m,
                            bool exclude_same_index);
// The same into an existing list, reusing its storage and the scratch buffers.
void find_neighbors(NeighborList& list, NeighborSearchScratch& scratch, const UniformGrid& grid,
                    std::span<const Vec3> queries, double radius_m, bool exclude_same_index);

// A permutation that orders points along a Morton (Z-order) curve of their grid cells, for cache
// locality: apply it with ParticleSet::permute. Ties keep index order (deterministic).
std::vector<Index> spatial_order(std::span<const Vec3> points, double cell_size_m);

// The neighbourhoods the solver needs: fluid-fluid (self excluded) and fluid-boundary.
struct Neighborhood {
  UniformGrid fluid_grid;
  NeighborList fluid;     // fluid neighbours of each fluid particle, self excluded
  NeighborList boundary;  // boundary neighbours of each fluid particle (empty lists if none)
  // One scratch per list: each is sized by its own list's previous length (find_neighbors).
  NeighborSearchScratch fluid_scratch;
  NeighborSearchScratch boundary_scratch;
};

// Rebuilds fluid grid and both lists. `boundary_grid` is built once for static boundary particles.
void update_neighbors(Neighborhood& neighborhood, std::span<const Vec3> fluid_positions,
                      const UniformGrid* boundary_grid, std::span<const Vec3> boundary_positions,
                      double support_radius_m);

template <class Fn>
void UniformGrid::for_each_candidate_run(const Vec3& x, Fn&& fn) const {
  if (sorted_points_.empty()) return;
  const std::int64_t cx = cell_coordinate(x.x());
  const std::int64_t cy = cell_coordinate(x.y());
  const std::int64_t cz = cell_coordinate(x.z());
  if (dense_) {
    if (!block_occupied_.empty()) {
      const std::int64_t kx = cx - cell_min_[0], ky = cy - cell_min_[1], kz = cz - cell_min_[2];
      const bool inside = kx >= 0 && kx < cell_count_[0] && ky >= 0 && ky < cell_count_[1] &&
                          kz >= 0 && kz < cell_count_[2];
      if (inside && !block_occupied_[dense_cell(kx, ky, kz)]) return;
    }
    // Three cells adjacent along x are adjacent in the cell order: one run per (dy, dz) row. A row
    // wholly one cell size or more away is left out, and a row's run is trimmed to the cells
    // within the remaining half-width (distances less 1e-12 of a cell, so that rounding in a
    // point's cell assignment never drops it).
    const double slack = 1e-12 * cell_size_;
    auto gap = [&](double coordinate, std::int64_t cell) {
      const double lo = static_cast<double>(cell) * cell_size_, hi = lo + cell_size_;
      const double d = coordinate < lo ? lo - coordinate : (coordinate >= hi ? coordinate - hi : 0.0);
      return std::max(d - slack, 0.0);
    };
    const double reach2 = cell_size_ * cell_size_;
    for (std::int64_t z = cz - 1; z <= cz + 1; ++z) {
      const std::int64_t kz = z - cell_min_[2];
      if (kz < 0 || kz >= cell_count_[2]) continue;
      const double gz = gap(x.z(), z);
      for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
        const std::int64_t ky = y - cell_min_[1];
        if (ky < 0 || ky >= cell_count_[1]) continue;
        const double gy = gap(x.y(), y);
        const double rest2 = reach2 - gy * gy - gz * gz;
        if (rest2 <= 0) continue;
        const double half = std::sqrt(rest2) + slack;
        const std::int64_t x_lo = std::max<std::int64_t>(
            std::max(cell_coordinate(x.x() - half), cx - 1) - cell_min_[0], 0);
        const std::int64_t x_hi = std::min<std::int64_t>(
            std::min(cell_coordinate(x.x() + half), cx + 1) - cell_min_[0], cell_count_[0] - 1);
        if (x_lo > x_hi) continue;
        const std::size_t row = dense_cell(0, ky, kz);
        const Index begin = bucket_start_[row + static_cast<std::size_t>(x_lo)];
        const Index end = bucket_start_[row + static_cast<std::size_t>(x_hi) + 1];
        if (begin < end) fn(begin, end);
      }
    }
    return;
  }
  std::size_t visited[27];
  int n_visited = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const std::size_t b = bucket_of(cx + dx, cy + dy, cz + dz);
        bool seen = false;  // two cells may share a bucket: visit each bucket once
        for (int k = 0; k < n_visited; ++k) seen = seen || visited[k] == b;
        if (seen) continue;
        visited[n_visited++] = b;
        if (bucket_start_[b] < bucket_start_[b + 1]) fn(bucket_start_[b], bucket_start_[b + 1]);
      }
}

inline std::size_t UniformGrid::bucket_of(std::int64_t cx, std::int64_t cy,
                                          std::int64_t cz) const {
  // Teschner et al. 2003 spatial hash primes.
  const std::uint64_t h = (static_cast<std::uint64_t>(cx) * 73856093ULL) ^
                          (static_cast<std::uint64_t>(cy) * 19349663ULL) ^
                          (static_cast<std::uint64_t>(cz) * 83492791ULL);
  return static_cast<std::size_t>(h % bucket_count_);
}

}  // namespace gsph::sph
