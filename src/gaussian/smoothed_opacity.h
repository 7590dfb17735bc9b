// The smoothed-opacity field of the internal filling (the paper, "Uniform Internal Filling"):
//   d(x) = sum_{i in N_k(x)} exp(-|x - p_i|^2 / (2 sigma^2)) o_i / sum_{i in N_k(x)} exp(...)
// over the k nearest surface Gaussians p_i within the neighbour radius (o_i: their opacities).
#pragma once
#include <span>
#include <vector>

#include "core/types.h"
#include "gaussian/point_kd_tree.h"

namespace gsph::gaussian {

struct SmoothedOpacityParameters {
  int k_neighbors = 8;           // the paper's k
  double neighbor_radius_m = 0;  // neighbours farther than this are left out (paper: 3.0 x grid spacing)
  double sigma_m = 0;            // smoothing width (paper: sigma scale 1.0 x r)
};

// d(x) for every query point; 0 where no surface Gaussian lies within the neighbour radius.
// `opacity` is aligned with the tree's points. Parallel over queries, deterministic.
std::vector<double> smoothed_opacity(const PointKdTree& surface, std::span<const double> opacity,
                                     std::span<const Vec3> queries,
                                     const SmoothedOpacityParameters& parameters);

}  // namespace gsph::gaussian
