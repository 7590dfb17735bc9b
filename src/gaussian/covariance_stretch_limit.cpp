#include "gaussian/covariance_stretch_limit.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Eigenvalues>

#include "core/errors.h"

namespace gsph::gaussian {

namespace {

// Relative safety margin of the cheap bounds: far above the eigen-solvers' round-off (~1e-15 of
// the largest eigenvalue for these well-conditioned matrices), so that where the bound says
// "within" the solvers' eigenvalues say so too.
constexpr double kBoundMargin = 1e-9;

// The comparisons of the limit's decision. Exact: plain comparisons. Guarded: also notes whether
// a and b are so close that another solver's eigenvalues (absolute error a few eps of the largest
// eigenvalue, closed form or iterative alike) could decide the other way.
struct Comparisons {
  bool guarded = false;
  double absolute_tolerance = 0;
  bool near = false;
  void note(double a, double b) {
    if (guarded && std::abs(a - b) <= absolute_tolerance + 1e-9 * std::max(std::abs(a), std::abs(b)))
      near = true;
  }
  bool less_equal(double a, double b) { note(a, b); return a <= b; }
  bool less(double a, double b) { note(a, b); return a < b; }
  bool greater(double a, double b) { note(a, b); return a > b; }
};

// The bounded variances from the variances of Sigma (ascending), or nothing if Sigma is within
// the limit; before_variances() gives those of Sigma before the step (taken only when needed).
template <class BeforeVariances>
std::optional<Vec3> bounded_variances(Vec3 lambda, BeforeVariances&& before_variances,
                                      double axis_limit_m, const CovarianceStretchLimit& limit,
                                      Comparisons& compare) {
  const double limit2 = limit.max_anisotropy * limit.max_anisotropy;
  const double axis2 = axis_limit_m * axis_limit_m;
  if (compare.less_equal(lambda[2], axis2) && compare.less_equal(lambda[2], lambda[0] * limit2))
    return std::nullopt;
  const Vec3 old = before_variances();  // only beyond the absolute bounds
  const double old_anisotropy = compare.greater(old[0], 0) ? std::sqrt(old[2] / old[0]) : 1e300;
  const double largest_cap = std::max(axis2, old[2]);
  const double anisotropy_cap = std::max(limit.max_anisotropy, old_anisotropy);
  const bool too_long = compare.greater(lambda[2], largest_cap);
  if (too_long) lambda[2] = largest_cap;
  const double smallest_allowed = lambda[2] / (anisotropy_cap * anisotropy_cap);
  const bool too_thin =
      compare.less(lambda[0], smallest_allowed) || compare.less(lambda[1], smallest_allowed);
  if (!too_long && !too_thin) return std::nullopt;
  for (int k = 0; k < 3; ++k) lambda[k] = std::clamp(lambda[k], smallest_allowed, lambda[2]);
  return lambda;
}

Mat3 assembled(const Mat3& axes, const Vec3& variances) {
  const Mat3 bounded = axes * variances.asDiagonal() * axes.transpose();
  return 0.5 * (bounded + bounded.transpose());
}

// The limit by the iterative QR eigen-solver (slower, the reference).
bool limit_stretch_iterative(Mat3& sigma, const Mat3& before, double axis_limit_m,
                             const CovarianceStretchLimit& limit) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma);
  Comparisons exact;
  const std::optional<Vec3> lambda = bounded_variances(
      eigen.eigenvalues(),
      [&] {
        return Vec3(Eigen::SelfAdjointEigenSolver<Mat3>(before, Eigen::EigenvaluesOnly).eigenvalues());
      },
      axis_limit_m, limit, exact);
  if (!lambda) return false;
  sigma = assembled(eigen.eigenvectors(), *lambda);
  return true;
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
  if (certainly_within_absolute_bounds(sigma, axis_limit_m * axis_limit_m, limit2)) return false;
  // Closed-form decomposition (Eigen's computeDirect: trigonometric roots of the characteristic
  // cubic); where a comparison of the decision is too close to call within round-off, the
  // iterative solver decides, so the decision is always the iterative solver's.
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(sigma);
  Comparisons guarded{true, 1e-10 * std::max(sigma.norm(), before.norm())};
  const std::optional<Vec3> lambda = bounded_variances(
      eigen.eigenvalues(),
      [&] {
        Eigen::SelfAdjointEigenSolver<Mat3> old;
        old.computeDirect(before, Eigen::EigenvaluesOnly);
        return Vec3(old.eigenvalues());
      },
      axis_limit_m, limit, guarded);
  if (guarded.near || !eigen.eigenvalues().allFinite())
    return limit_stretch_iterative(sigma, before, axis_limit_m, limit);
  if (!lambda) return false;
  sigma = assembled(eigen.eigenvectors(), *lambda);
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
