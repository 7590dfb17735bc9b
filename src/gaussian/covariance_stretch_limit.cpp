#include "gaussian/covariance_stretch_limit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

struct Principal {
  double largest_variance = 0;
  double anisotropy = 1;  // sqrt(largest / smallest variance)
};

Principal principal_of(const Mat3& sigma) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma, Eigen::EigenvaluesOnly);
  const Vec3 lambda = eigen.eigenvalues();  // ascending
  Principal p;
  p.largest_variance = lambda[2];
  p.anisotropy = lambda[0] > 0 ? std::sqrt(lambda[2] / lambda[0]) : 1e300;
  return p;
}

}  // namespace

std::size_t limit_covariance_stretch(ParticleSet& particles, const std::vector<Mat3>& before,
                                     double support_radius_m, const CovarianceStretchLimit& limit) {
  if (!limit.enabled) return 0;
  const std::size_t n = particles.size();
  GSPH_CHECK(before.size() == n, "one covariance before the step per particle");
  const double axis_limit = limit.max_axis_over_support_radius * support_radius_m;
  std::vector<std::uint8_t> changed(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Mat3& sigma = particles.covariance_m2[i];
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma);
    Vec3 lambda = eigen.eigenvalues();  // ascending
    const double limit2 = limit.max_anisotropy * limit.max_anisotropy;
    if (lambda[2] <= axis_limit * axis_limit && lambda[0] * limit2 >= lambda[2]) continue;
    const Principal old = principal_of(before[i]);  // only beyond the absolute bounds
    const double largest_cap = std::max(axis_limit * axis_limit, old.largest_variance);
    const double anisotropy_cap = std::max(limit.max_anisotropy, old.anisotropy);
    const bool too_long = lambda[2] > largest_cap;
    if (too_long) lambda[2] = largest_cap;
    const double smallest_allowed = lambda[2] / (anisotropy_cap * anisotropy_cap);
    const bool too_thin = lambda[0] < smallest_allowed || lambda[1] < smallest_allowed;
    if (!too_long && !too_thin) continue;
    for (int k = 0; k < 3; ++k) lambda[k] = std::clamp(lambda[k], smallest_allowed, lambda[2]);
    const Mat3& axes = eigen.eigenvectors();
    const Mat3 bounded = axes * lambda.asDiagonal() * axes.transpose();
    sigma = 0.5 * (bounded + bounded.transpose());
    changed[i] = 1;
  }
  std::size_t count = 0;
  for (std::uint8_t c : changed) count += c;
  return count;
}

}  // namespace gsph::gaussian
