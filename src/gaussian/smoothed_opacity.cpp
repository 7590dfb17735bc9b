#include "gaussian/smoothed_opacity.h"

#include <cmath>

#include "core/errors.h"

namespace gsph::gaussian {

std::vector<double> smoothed_opacity(const PointKdTree& surface, std::span<const double> opacity,
                                     std::span<const Vec3> queries,
                                     const SmoothedOpacityParameters& parameters) {
  GSPH_CHECK(opacity.size() == surface.size(), "one opacity per surface Gaussian");
  GSPH_CHECK(parameters.sigma_m > 0 && parameters.k_neighbors > 0, "sigma > 0 and k > 0");
  std::vector<double> field(queries.size(), 0.0);
  const double radius_sq = parameters.neighbor_radius_m * parameters.neighbor_radius_m;
  const double inv_two_sigma_sq = 1.0 / (2.0 * parameters.sigma_m * parameters.sigma_m);
  const long n = static_cast<long>(queries.size());
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long q = 0; q < n; ++q) {
      surface.nearest(queries[q], std::size_t(parameters.k_neighbors), near);
      // Weights relative to the nearest neighbour: the ratio is unchanged, and it cannot
      // underflow to 0/0 far from the surface (exp(-d^2/2sigma^2) does for d > ~38 sigma).
      double weighted = 0, weights = 0;
      for (const Neighbor& nb : near) {
        if (nb.distance_sq_m2 > radius_sq) break;  // sorted nearest first
        const double w = std::exp(-(nb.distance_sq_m2 - near[0].distance_sq_m2) * inv_two_sigma_sq);
        weighted += w * opacity[nb.index];
        weights += w;
      }
      field[q] = weights > 0 ? weighted / weights : 0.0;
    }
  }
  return field;
}

}  // namespace gsph::gaussian
