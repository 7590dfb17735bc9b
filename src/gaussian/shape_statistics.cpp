#include "gaussian/shape_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace gsph::gaussian {

ShapeStatistics shape_statistics(const std::vector<Mat3>& covariances_m2, double particle_radius_m) {
  ShapeStatistics out;
  const std::size_t n = covariances_m2.size();
  if (n == 0) return out;
  std::vector<double> largest(n);
  std::vector<double> ratio(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariances_m2[i], Eigen::EigenvaluesOnly);
    const double top = std::max(eigen.eigenvalues()[2], 0.0);
    const double bottom = std::max(eigen.eigenvalues()[0], 0.0);
    largest[i] = std::sqrt(top);
    ratio[i] = bottom > 0 ? std::sqrt(top / bottom) : std::numeric_limits<double>::infinity();
  }
  std::size_t at_least_3_9 = 0, at_least_2 = 0;
  for (double q : ratio) {
    at_least_3_9 += q >= 3.9 ? 1 : 0;
    at_least_2 += q >= 2.0 ? 1 : 0;
  }
  out.ratio_at_least_3_9_fraction = double(at_least_3_9) / double(n);
  out.ratio_at_least_2_fraction = double(at_least_2) / double(n);
  const std::size_t middle = (n - 1) / 2;
  std::nth_element(largest.begin(), largest.begin() + std::ptrdiff_t(middle), largest.end());
  out.median_largest_axis_over_r = largest[middle] / particle_radius_m;
  return out;
}

}  // namespace gsph::gaussian
