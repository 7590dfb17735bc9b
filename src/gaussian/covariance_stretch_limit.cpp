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
// A Gaussian before the step beyond the absolute bounds by less than this (relative) counts as
// within them: its caps are then the bounds themselves, decided without an iterative eigen-solve
// (a Gaussian held at the caps sits on them up to round-off, and its caps crept up by round-off).
constexpr double kCapTolerance = 1e-6;
// A nearly repeated pair of eigenvalues is clamped in closed form only when both are beyond the
// same bound, or both inside the caps, by this (relative to lambda_max), far above their
// closed-form error of ~1e-8.
constexpr double kPairMargin = 1e-6;
// The closed-form eigen-decomposition is used only where the eigenvalues are this far apart
// (relative to the largest): its eigenvectors then carry O(eps / 0.05^2), about 9e-14 (measured
// against the iterative solver: docs/validation.md#covariance-stretch-closed-form).
constexpr double kSeparation = 0.05;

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

// Sylvester's criterion: sign (Sigma - shift I), sign = +-1, is positive definite iff its leading
// minors are. Written out: at -O2 the Eigen expression for the shifted matrix stayed a call.
bool shifted_positive_definite(const Mat3& sigma, double shift, double sign) {
  const double m00 = sign * (sigma(0, 0) - shift), m11 = sign * (sigma(1, 1) - shift);
  const double m22 = sign * (sigma(2, 2) - shift);
  const double m01 = sign * sigma(0, 1), m02 = sign * sigma(0, 2), m12 = sign * sigma(1, 2);
  const double det = m00 * (m11 * m22 - m12 * m12) - m01 * (m01 * m22 - m12 * m02) + m02 * (m01 * m12 - m11 * m02);
  return m00 > 0 && m00 * m11 - m01 * m01 > 0 && det > 0;
}

// lambda_max <= q + 2p, q = tr / 3, p^2 = |Sigma - q I|_F^2 / 6 (Smith 1961); equality when the two
// smaller eigenvalues coincide.
double smith_upper_bound(const Mat3& sigma) {
  const double q = (sigma(0, 0) + sigma(1, 1) + sigma(2, 2)) * (1.0 / 3);
  const double a = sigma(0, 0) - q, b = sigma(1, 1) - q, c = sigma(2, 2) - q;
  const double off = sigma(0, 1) * sigma(0, 1) + sigma(0, 2) * sigma(0, 2) + sigma(1, 2) * sigma(1, 2);
  return q + 2 * std::sqrt((a * a + b * b + c * c + 2 * off) * (1.0 / 6));
}

// The eigenvalues by Smith's (1961) closed form q + p beta_k, q = tr / 3, p^2 = |Sigma - q I|_F^2 / 6:
// the beta_k = 2 cos(acos(y) / 3 + 2 pi k / 3) are the roots of beta^3 - 3 beta = 2 y,
// y = det(B) / 2, B = (Sigma - q I) / p. Solved without trigonometry: the root of largest
// magnitude r (sign y) lies in [sqrt 3, 2], where f' >= 6, so a polynomial guess (error 2.6e-6)
// and one Halley step give it to round-off; the other two are the roots of the quadratic left.
// A nearly repeated pair is ill-conditioned in any form: it carries up to about sqrt(eps) p of
// error, while one apart from the others by kSeparation of the largest has O(eps p / kSeparation),
// and its eigenvector O(eps / kSeparation^2).
struct ClosedFormEigenvalues {
  Vec3 lambda = Vec3::Zero();  // ascending
  bool low_apart = false;      // lambda_1 - lambda_0 >= kSeparation lambda_2
  bool high_apart = false;     // lambda_2 - lambda_1 >= kSeparation lambda_2
};
ClosedFormEigenvalues closed_form_eigenvalues(const Mat3& sigma) {
  ClosedFormEigenvalues out;
  const double s01 = sigma(0, 1), s02 = sigma(0, 2), s12 = sigma(1, 2);
  const double q = (sigma(0, 0) + sigma(1, 1) + sigma(2, 2)) * (1.0 / 3);
  const double a = sigma(0, 0) - q, b = sigma(1, 1) - q, c = sigma(2, 2) - q;
  const double p2 = (a * a + b * b + c * c + 2 * (s01 * s01 + s02 * s02 + s12 * s12)) * (1.0 / 6);
  if (!(p2 > 0)) return out;
  const double p = std::sqrt(p2);
  const double shifted_det = a * (b * c - s12 * s12) - s01 * (s01 * c - s12 * s02) + s02 * (s01 * s12 - b * s02);
  const double y = std::clamp(shifted_det / (2 * p2 * p), -1.0, 1.0);
  const double t = std::fabs(y);
  // Least-squares quintic of 2 cos(acos(t) / 3) on [0, 1], then one Halley step (cubic convergence).
  const double guess =
      1.7320534 +
      t * (0.33321908 + t * (-0.094983746 + t * (0.043731385 + t * (-0.017944534 + t * 0.0039263548))));
  const double f = guess * (guess * guess - 3) - 2 * t, df = 3 * (guess * guess - 1);
  const double r = guess - 2 * f * df / (2 * df * df - 6 * guess * f);
  // beta^3 - 3 beta - 2t = (beta - r)(beta^2 + r beta + r^2 - 3): the others are (-r -+ spread) / 2.
  const double spread = std::sqrt(std::max(0.0, 3 * (2 - r) * (2 + r)));
  const Vec3 beta = y >= 0 ? Vec3(-0.5 * (r + spread), 0.5 * (spread - r), r)
                           : Vec3(-r, 0.5 * (r - spread), 0.5 * (r + spread));
  out.lambda = Vec3::Constant(q) + p * beta;
  const double gap = kSeparation * out.lambda[2];
  out.low_apart = out.lambda[1] - out.lambda[0] >= gap;
  out.high_apart = out.lambda[2] - out.lambda[1] >= gap;
  return out;
}

// Sigma + g(Sigma) for symmetric Sigma with the simple eigenvalues lambda, g the quadratic through
// (lambda_k, change_k) in Newton's form: sum_k change_k P_k without eigenvectors
// (Sylvester's formula). The divided differences carry O(eps / kSeparation^2) of the change.
Mat3 add_spectral_change(const Mat3& sigma, const Vec3& lambda, const Vec3& change) {
  const double d01 = (change[1] - change[0]) / (lambda[1] - lambda[0]);
  const double d12 = (change[2] - change[1]) / (lambda[2] - lambda[1]);
  const double d012 = (d12 - d01) / (lambda[2] - lambda[0]);
  Mat3 a = sigma, b = sigma;
  for (int k = 0; k < 3; ++k) a(k, k) -= lambda[0], b(k, k) -= lambda[1];
  // Upper triangle only: a and b commute, so a b is symmetric and the result is symmetric as stored.
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const double ab = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
      out(i, j) = out(j, i) = sigma(i, j) + d01 * a(i, j) + d012 * ab + (i == j ? change[0] : 0.0);
    }
  return out;
}

// v v^T of the unit eigenvector v of a simple eigenvalue of symmetric Sigma: the rows of
// Sigma - lambda I span the plane normal to v, so v is their largest cross product, normalised.
Mat3 simple_projector(const Mat3& sigma, double lambda) {
  const Mat3 m = sigma - lambda * Mat3::Identity();
  const Vec3 c01 = m.row(0).transpose().cross(m.row(1).transpose());
  const Vec3 c02 = m.row(0).transpose().cross(m.row(2).transpose());
  const Vec3 c12 = m.row(1).transpose().cross(m.row(2).transpose());
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const Vec3& best = n01 >= n02 ? (n01 >= n12 ? c01 : c12) : (n02 >= n12 ? c02 : c12);
  return (best * best.transpose()) / std::max({n01, n02, n12});
}

}  // namespace

bool certainly_within_absolute_bounds(const Mat3& sigma, double largest_variance_m2,
                                      double max_variance_ratio) {
  // Written out for a symmetric Sigma: this runs for every Gaussian every step.
  const double s00 = sigma(0, 0), s11 = sigma(1, 1), s22 = sigma(2, 2);
  const double s01 = sigma(0, 1), s02 = sigma(0, 2), s12 = sigma(1, 2);
  // Sylvester's criterion: positive definite iff the leading principal minors are positive.
  const double minor01 = s00 * s11 - s01 * s01;
  const double minor02 = s00 * s22 - s02 * s02;
  const double minor12 = s11 * s22 - s12 * s12;
  const double det = s00 * minor12 - s01 * (s01 * s22 - s12 * s02) + s02 * (s01 * s12 - s11 * s02);
  if (!(s00 > 0 && minor01 > 0 && det > 0)) return false;
  // Eigenvalues are q + 2p cos(theta + 2 pi k / 3) with q = tr / 3, p^2 = |Sigma - q I|_F^2 / 6
  // (Smith 1961), so lambda_max <= q + 2p; lambda_min = det / (lambda_mid lambda_max) >= det / c2
  // with c2 the sum of the principal 2x2 minors (each term of c2 is positive).
  const double q = (s00 + s11 + s22) * (1.0 / 3);  // products: divisions were its largest cost
  const double off = s01 * s01 + s02 * s02 + s12 * s12;
  const double p = std::sqrt(((s00 - q) * (s00 - q) + (s11 - q) * (s11 - q) + (s22 - q) * (s22 - q) +
                              2 * off) * (1.0 / 6));
  const double largest_bound = (q + 2 * p) * (1 + kBoundMargin);
  if (!(largest_bound <= largest_variance_m2)) return false;
  // smallest_bound = max(q - 2p, det / c2), compared without the division (c2 > 0).
  const double c2 = minor01 + minor02 + minor12;
  const double scale = (1 - kBoundMargin) * max_variance_ratio;
  return (q - 2 * p) * scale >= largest_bound || det * scale >= largest_bound * c2;
}

StretchCaps stretch_caps(const Mat3& before, double axis2_m2, double max_anisotropy) {
  const double ratio = max_anisotropy * max_anisotropy;
  // lambda_max(before) <= bound iff bound I - before is positive definite; then lambda_min >=
  // u / ratio, u an upper bound of lambda_max, proves the anisotropy. The anisotropy's tolerance
  // is the larger, so that a Gaussian held at both caps passes by 3e-6, not by round-off.
  const double largest_bound = axis2_m2 * (1 + kCapTolerance);
  if (shifted_positive_definite(before, largest_bound, -1)) {
    const double upper = std::min(largest_bound, smith_upper_bound(before));
    if (shifted_positive_definite(before, upper / (ratio * (1 + 4 * kCapTolerance)), 1))
      return {axis2_m2, max_anisotropy};
  }
  // Otherwise from the closed-form eigenvalues (within about 1e-8 of the true ones, far below the
  // tolerance), where they are apart also as caps; the iterative solver where not.
  const ClosedFormEigenvalues e = closed_form_eigenvalues(before);
  const bool within = e.lambda[2] <= largest_bound && e.lambda[2] <= e.lambda[0] * ratio * (1 + kCapTolerance);
  if (within) return {axis2_m2, max_anisotropy};
  Principal old;
  if (e.low_apart && e.high_apart) {
    old.largest_variance = e.lambda[2];
    old.anisotropy = e.lambda[0] > 0 ? std::sqrt(e.lambda[2] / e.lambda[0]) : 1e300;
  } else {
    old = principal_of(before);
  }
  return {std::max(axis2_m2, old.largest_variance), std::max(max_anisotropy, old.anisotropy)};
}

bool limit_stretch_closed_form(Mat3& sigma, const StretchCaps& caps, bool& changed) {
  const ClosedFormEigenvalues e = closed_form_eigenvalues(sigma);
  const double k2 = caps.anisotropy * caps.anisotropy;
  changed = false;
  if (e.low_apart && e.high_apart) {
    // Sigma + sum_k (clamped_k - lambda_k) v_k v_k^T.
    const double largest = std::min(e.lambda[2], caps.largest_variance_m2);
    const double floor = largest / k2;
    const Vec3 change = e.lambda.cwiseMax(floor).cwiseMin(largest) - e.lambda;
    changed = (change.array() != 0).any();
    if (changed) sigma = add_spectral_change(sigma, e.lambda, change);
    return true;
  }
  // A nearly repeated pair is handled only where the clamp treats both alike, by a margin far above
  // their error: the result then needs only P_s of the separated eigenvalue.
  const double margin = kPairMargin * e.lambda[2];
  // All inside the caps (a disc whose top pair is below the cap, the cheap bound's loosest case).
  if (e.lambda[2] < caps.largest_variance_m2 - margin && e.lambda[0] - e.lambda[2] / k2 > margin) return true;
  if (e.low_apart && e.lambda[1] - caps.largest_variance_m2 > margin) {  // both top ones at the cap
    const double largest = caps.largest_variance_m2;
    const double bottom = std::clamp(e.lambda[0], largest / k2, largest);
    const Mat3 p0 = simple_projector(sigma, e.lambda[0]);
    sigma = bottom * p0 + largest * (Mat3::Identity() - p0);
  } else if (e.high_apart) {  // both thin ones at the floor, or both above it
    const double largest = std::min(e.lambda[2], caps.largest_variance_m2);
    const double floor = largest / k2;
    if (floor - e.lambda[1] > margin) {
      const Mat3 p2 = simple_projector(sigma, e.lambda[2]);
      sigma = largest * p2 + floor * (Mat3::Identity() - p2);
    } else if (e.lambda[0] - floor > margin) {  // both thin ones above the floor: only the top moves
      if (largest == e.lambda[2]) return true;
      sigma += (largest - e.lambda[2]) * simple_projector(sigma, e.lambda[2]);
    } else {
      return false;
    }
  } else {
    return false;
  }
  sigma = 0.5 * (sigma + sigma.transpose());
  changed = true;
  return true;
}

bool limit_stretch_by_eigen_solver(Mat3& sigma, const StretchCaps& caps) {
  // The iterative QR solver, not the closed form (computeDirect): the limit makes repeated
  // eigenvalues (both thin axes clamped alike), where the closed form's eigenvalues lose digits
  // (measured on the default case: Sigma 50x further from the previous code's).
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma);
  Vec3 lambda = eigen.eigenvalues();  // ascending
  const bool too_long = lambda[2] > caps.largest_variance_m2;
  if (too_long) lambda[2] = caps.largest_variance_m2;
  const double smallest_allowed = lambda[2] / (caps.anisotropy * caps.anisotropy);
  const bool too_thin = lambda[0] < smallest_allowed || lambda[1] < smallest_allowed;
  if (!too_long && !too_thin) return false;
  for (int k = 0; k < 3; ++k) lambda[k] = std::clamp(lambda[k], smallest_allowed, lambda[2]);
  const Mat3& axes = eigen.eigenvectors();
  const Mat3 bounded = axes * lambda.asDiagonal() * axes.transpose();
  sigma = 0.5 * (bounded + bounded.transpose());
  return true;
}

bool limit_stretch(Mat3& sigma, const Mat3& before, double axis_limit_m,
                   const CovarianceStretchLimit& limit) {
  const double limit2 = limit.max_anisotropy * limit.max_anisotropy;
  const double axis2 = axis_limit_m * axis_limit_m;
  if (certainly_within_absolute_bounds(sigma, axis2, limit2)) return false;
  const StretchCaps caps = stretch_caps(before, axis2, limit.max_anisotropy);
  bool changed = false;
  if (limit_stretch_closed_form(sigma, caps, changed)) return changed;
  return limit_stretch_by_eigen_solver(sigma, caps);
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
