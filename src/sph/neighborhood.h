// Fixed-radius neighbour search: a hashed uniform grid (cell size = radius) built by a counting
// sort, and compressed (CSR) neighbour lists in a fixed order, so that every gather over them is
// bitwise deterministic for any thread count. Works for points anywhere (no fixed domain).
#pragma once
#include <span>
#include <vector>

#include "core/types.h"

namespace gsph::sph {

// Compressed neighbour lists: the neighbours of query i are indices[offsets[i] .. offsets[i+1]).
struct NeighborList {
  std::vector<Index> offsets;  // [n_queries + 1]
  std::vector<Index> indices;  // [total pairs], into the searched point set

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

// A uniform grid over a point set, stored as points sorted by hashed cell (counting sort, stable).
// Hash collisions only add candidates, which the distance test removes.
class UniformGrid {
 public:
  void build(std::span<const Vec3> points, double cell_size_m);

  double cell_size_m() const { return cell_size_; }
  std::size_t point_count() const { return sorted_points_.size(); }

  // Calls fn(j) for every point j of the built set in the 27 cells around x (a superset of the
  // points within one cell size of x), each at most once, in a fixed order.
  template <class Fn>
  void for_each_candidate(const Vec3& x, Fn&& fn) const;

 private:
  std::size_t bucket_of(std::int64_t cx, std::int64_t cy, std::int64_t cz) const;

  double cell_size_ = 0;
  std::size_t bucket_count_ = 0;
  std::vector<Index> bucket_start_;   // [bucket_count + 1]
  std::vector<Index> sorted_points_;  // point indices ordered by bucket, then by index
};

// Neighbours within `radius_m` (|x_i - x_j| < radius) of every query among the grid's points.
// If `exclude_same_index`, j == i is skipped (queries and grid points are the same set).
NeighborList find_neighbors(const UniformGrid& grid, std::span<const Vec3> grid_points,
                            std::span<const Vec3> queries, double radius_m,
                            bool exclude_same_index);

// A permutation that orders points along a Morton (Z-order) curve of their grid cells, for cache
// locality: apply it with ParticleSet::permute. Ties keep index order (deterministic).
std::vector<Index> spatial_order(std::span<const Vec3> points, double cell_size_m);

// The neighbourhoods the solver needs: fluid-fluid (self excluded) and fluid-boundary.
struct Neighborhood {
  UniformGrid fluid_grid;
  NeighborList fluid;     // fluid neighbours of each fluid particle, self excluded
  NeighborList boundary;  // boundary neighbours of each fluid particle (empty lists if none)
};

// Rebuilds fluid grid and both lists. `boundary_grid` is built once for static boundary particles.
void update_neighbors(Neighborhood& neighborhood, std::span<const Vec3> fluid_positions,
                      const UniformGrid* boundary_grid, std::span<const Vec3> boundary_positions,
                      double support_radius_m);

template <class Fn>
void UniformGrid::for_each_candidate(const Vec3& x, Fn&& fn) const {
  if (sorted_points_.empty()) return;
  const std::int64_t cx = static_cast<std::int64_t>(std::floor(x.x() / cell_size_));
  const std::int64_t cy = static_cast<std::int64_t>(std::floor(x.y() / cell_size_));
  const std::int64_t cz = static_cast<std::int64_t>(std::floor(x.z() / cell_size_));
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
        for (Index s = bucket_start_[b]; s < bucket_start_[b + 1]; ++s) fn(sorted_points_[s]);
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
