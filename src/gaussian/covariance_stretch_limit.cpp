#include "gaussian/covariance_stretch_limit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

// Relative safety margin of the cheap bounds: far above the eigen-solvers' round-off (~1e-15 of
// the largest eigenvalue for these well-conditioned matrices), so that where the bound says
// "within" the solvers' eigenvalues say so too.
constexpr double kBoundMargin = 1e-9;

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

bool certainly_within_absolute_bounds(const Mat3& sigma, double largest_variance_m2,
                                      double max_variance_ratio) {
  // Sylvester's criterion: positive definite iff the leading principal minors are positive.
  const double minor2 = sigma(0, 0) * sigma(1, 1) - sigma(0, 1) * sigma(0, 1);
  const double det = sigma.determinant();
  if (!(sigma(0, 0) > 0 && minor2 > 0 && det > 0)) return false;
  // Eigenvalues are q + 2p cos(theta + 2 pi k / 3) with q = tr / 3, p^2 = |Sigma - q I|_F^2 / 6
  // (Smith 1961), so lambda_max <= q + 2p; lambda_min = det / (lambda_mid lambda_max) >= det / c2
  // with c2 the sum of the principal 2x2 minors (each term of c2 is positive).
  const double q = sigma.trace() / 3;
  const double p = std::sqrt((sigma - q * Mat3::Identity()).squaredNorm() / 6);
  const double largest_bound = (q + 2 * p) * (1 + kBoundMargin);
  const double c2 = minor2 + sigma(0, 0) * sigma(2, 2) - sigma(0, 2) * sigma(0, 2) +
                    sigma(1, 1) * sigma(2, 2) - sigma(1, 2) * sigma(1, 2);
  const double smallest_bound = std::max(q - 2 * p, det / c2) * (1 - kBoundMargin);
  return largest_bound <= largest_variance_m2 && smallest_bound * max_variance_ratio >= largest_bound;
}

bool limit_stretch(Mat3& sigma, const Mat3& before, double axis_limit_m,
                   const CovarianceStretchLimit& limit) {
  const double limit2 = limit.max_anisotropy * limit.max_anisotropy;
  const double axis2 = axis_limit_m * axis_limit_m;
  if (certainly_within_absolute_bounds(sigma, axis2, limit2)) return false;
  // The iterative QR solver, not the closed form (computeDirect): the limit makes repeated
  // eigenvalues (both thin axes clamped alike), where the closed form's eigenvalues lose digits
  // (measured on the default case: Sigma 50x further from the previous code's).
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma);
  Vec3 lambda = eigen.eigenvalues();  // ascending
  if (lambda[2] <= axis2 && lambda[0] * limit2 >= lambda[2]) return false;
  const Principal old = principal_of(before);  // only beyond the absolute bounds
  const double largest_cap = std::max(axis2, old.largest_variance);
  const double anisotropy_cap = std::max(limit.max_anisotropy, old.anisotropy);
  const bool too_long = lambda[2] > largest_cap;
  if (too_long) lambda[2] = largest_cap;
  const double smallest_allowed = lambda[2] / (anisotropy_cap * anisotropy_cap);
  const bool too_thin = lambda[0] < smallest_allowed || lambda[1] < smallest_allowed;
  if (!too_long && !too_thin) return false;
  for (int k = 0; k < 3; ++k) lambda[k] = std::clamp(lambda[k], smallest_allowed, lambda[2]);
  const Mat3& axes = eigen.eigenvectors();
  const Mat3 bounded = axes * lambda.asDiagonal() * axes.transpose();
  sigma = 0.5 * (bounded + bounded.transpose());
  return true;
}

std::size_t limit_covariance_stretch(ParticleSet& particles, const std::vector<Mat3>& before,
                                     double support_radius_m, const CovarianceStretchLimit& limit) {
  if (!limit.enabled) return 0;
  const std::size_t n = particles.size();
  GSPH_CHECK(before.size() == n, "one covariance before the step per particle");
  const double axis_limit = limit.max_axis_over_support_radius * support_radius_m;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i)
    if (limit_stretch(particles.covariance_m2[i], before[i], axis_limit, limit)) ++count;
  return count;
}

}  // namespace gsph::gaussian
