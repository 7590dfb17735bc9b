// k-nearest-neighbour queries over a fixed set of 3D points (nanoflann's k-d tree), for the
// internal filling: the smoothed-opacity field, the nearest surface Gaussian of a seed and the
// outward directions. Built once, queried read-only (thread-safe); results are deterministic.
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "core/types.h"

namespace gsph::gaussian {

struct Neighbor {
  Index index = 0;
  double distance_sq_m2 = 0;
};

class PointKdTree {
 public:
  // Keeps a copy of the points. An empty set is allowed (every query then finds nothing).
  explicit PointKdTree(std::span<const Vec3> points);
  ~PointKdTree();
  PointKdTree(const PointKdTree&) = delete;
  PointKdTree& operator=(const PointKdTree&) = delete;

  std::size_t size() const { return points_.size(); }
  const Vec3& point(Index i) const { return points_[i]; }

  // The min(k, size) nearest points of x, nearest first (ties: lower index first), written to
  // `out` (resized). Returns how many were found.
  std::size_t nearest(const Vec3& x, std::size_t k, std::vector<Neighbor>& out) const;

  // The nearest point of x. Requires a non-empty set.
  Neighbor nearest_one(const Vec3& x) const;

  struct Impl;

 private:
  std::vector<Vec3> points_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gsph::gaussian
