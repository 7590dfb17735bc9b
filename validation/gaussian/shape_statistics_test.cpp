// The Gaussians' shape statistics of fidelity.csv (gaussian/shape_statistics.h) on Gaussians of
// known axes.
#include <gtest/gtest.h>

#include <random>

#include "gaussian/shape_statistics.h"

namespace gsph::gaussian {
namespace {

Mat3 turned(const Vec3& axes, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Mat3 q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  return q * axes.cwiseProduct(axes).asDiagonal() * q.transpose();
}

TEST(ShapeStatistics, FractionsAndMedianOfKnownAxes) {
  std::mt19937 rng(7);
  const double r = 0.005;
  std::vector<Mat3> sigma;
  for (int k = 0; k < 10; ++k) sigma.push_back(turned(Vec3(4 * r, r, r), rng));     // ratio 4: both
  for (int k = 0; k < 20; ++k) sigma.push_back(turned(Vec3(2.5 * r, r, 2 * r), rng));  // ratio 2.5
  for (int k = 0; k < 10; ++k) sigma.push_back(turned(Vec3(r, 2.2 * r, 2.2 * r), rng));  // ratio 2.2
  for (int k = 0; k < 61; ++k) sigma.push_back(turned(Vec3(0.9 * r, r, r), rng));    // ratio 1.11
  const ShapeStatistics s = shape_statistics(sigma, r);
  EXPECT_DOUBLE_EQ(s.ratio_at_least_3_9_fraction, 10.0 / 101);
  EXPECT_DOUBLE_EQ(s.ratio_at_least_2_fraction, 40.0 / 101);
  // Largest axes: 10 x 4r, 20 x 2.5r, 10 x 2.2r, 61 x r: the median (51st of 101) is r.
  EXPECT_NEAR(s.median_largest_axis_over_r, 1.0, 1e-12);
}

}  // namespace
}  // namespace gsph::gaussian
