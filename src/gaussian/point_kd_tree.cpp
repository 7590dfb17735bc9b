#include "gaussian/point_kd_tree.h"

#include <algorithm>
#include <nanoflann.hpp>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

// nanoflann's dataset interface over the stored points.
struct PointCloudAdaptor {
  const std::vector<Vec3>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // let nanoflann compute the bounding box
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloudAdaptor>, PointCloudAdaptor, 3, Index>;

}  // namespace

struct PointKdTree::Impl {
  PointCloudAdaptor adaptor;
  Tree tree;
  Impl(const std::vector<Vec3>* points)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

PointKdTree::PointKdTree(std::span<const Vec3> points) : points_(points.begin(), points.end()) {
  if (!points_.empty()) impl_ = std::make_unique<Impl>(&points_);
}

PointKdTree::~PointKdTree() = default;

std::size_t PointKdTree::nearest(const Vec3& x, std::size_t k, std::vector<Neighbor>& out) const {
  out.clear();
  if (points_.empty() || k == 0) return 0;
  k = std::min(k, points_.size());
  std::vector<Index> indices(k);
  std::vector<double> distances(k);
  const double query[3] = {x.x(), x.y(), x.z()};
  const std::size_t found = impl_->tree.knnSearch(query, k, indices.data(), distances.data());
  out.resize(found);
  for (std::size_t n = 0; n < found; ++n) out[n] = {indices[n], distances[n]};
  // The tree's order among equal distances depends on its traversal; fix it by index.
  std::stable_sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.distance_sq_m2 < b.distance_sq_m2 ||
           (a.distance_sq_m2 == b.distance_sq_m2 && a.index < b.index);
  });
  return found;
}

Neighbor PointKdTree::nearest_one(const Vec3& x) const {
  GSPH_CHECK(!points_.empty(), "nearest point of an empty set");
  std::vector<Neighbor> one;
  nearest(x, 1, one);
  return one[0];
}

}  // namespace gsph::gaussian
