#include "core/covariance.h"

#include <cmath>
#include <limits>

#include "core/errors.h"

namespace gsph {

Mat3 covariance_from_scale_rotation(const Vec3& scale_m, const Eigen::Quaterniond& rotation) {
  const double norm = rotation.norm();
  GSPH_CHECK(norm > 0 && std::isfinite(norm), "a zero or non-finite quaternion has no rotation");
  // 3DGS: Sigma = R S S^T R^T (Kerbl et al. 2023, Eq. 6).
  const Mat3 r = Eigen::Quaterniond(rotation.coeffs() / norm).toRotationMatrix();
  const Mat3 rs = r * scale_m.asDiagonal();
  return rs * rs.transpose();
}

Eigen::Quaterniond canonical_quaternion(const Eigen::Quaterniond& q) {
  const double components[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double c : components) {
    if (c > 0) return q;
    if (c < 0) return Eigen::Quaterniond(-q.coeffs());
  }
  return q;
}

namespace {

// Flips v so that its largest-magnitude component (first one on ties) is positive.
Vec3 with_positive_dominant_component(const Vec3& v) {
  int k = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(v[d]) > std::abs(v[k])) k = d;
  return v[k] < 0 ? Vec3(-v) : v;
}

}  // namespace

ScaleRotation scale_rotation_from_covariance(const Mat3& covariance_m2) {
  // Symmetrise first: callers' Sigma is symmetric up to round-off, the solver reads one triangle.
  const Mat3 symmetric = 0.5 * (covariance_m2 + covariance_m2.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(symmetric);
  GSPH_CHECK(eigen.info() == Eigen::Success, "symmetric 3x3 eigendecomposition failed");
  const Vec3 ascending = eigen.eigenvalues();
  const Mat3& vectors = eigen.eigenvectors();
  ScaleRotation out;
  Mat3 r;
  for (int k = 0; k < 3; ++k) {
    const double lambda = std::max(ascending[2 - k], std::numeric_limits<double>::min());
    out.scale_m[k] = std::sqrt(lambda);
  }
  r.col(0) = with_positive_dominant_component(vectors.col(2));
  r.col(1) = with_positive_dominant_component(vectors.col(1));
  r.col(2) = r.col(0).cross(r.col(1));
  out.rotation = canonical_quaternion(Eigen::Quaterniond(r).normalized());
  return out;
}

Mat3 covariance_sqrt(const Mat3& covariance_m2) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(0.5 * (covariance_m2 + covariance_m2.transpose()));
  const Vec3 root = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eigen.eigenvectors() * root.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace gsph
