// Covariance of a Gaussian from its scale and rotation (Sigma = R S S^T R^T, the 3DGS
// parameterisation) and back, with one canonical choice of axis order and quaternion sign.
#pragma once
#include "core/types.h"

namespace gsph {

// A Gaussian's shape in activated form: standard deviations along its axes (m) and the rotation
// taking the axes to world, as a unit quaternion (w, x, y, z).
struct ScaleRotation {
  Vec3 scale_m = Vec3::Ones();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// Sigma = R diag(scale^2) R^T with R the rotation of the quaternion (w, x, y, z). The quaternion
// need not be normalised (3DGS files store it raw): it is normalised here; it must not be zero.
Mat3 covariance_from_scale_rotation(const Vec3& scale_m, const Eigen::Quaterniond& rotation);

// Inverse of covariance_from_scale_rotation for a symmetric positive definite Sigma, canonical:
// - scales in descending order (scale_m[0] largest),
// - axis columns of R: columns 0 and 1 have their largest-magnitude component positive (the
//   first such component on ties), column 2 = column 0 x column 1 (so det R = +1),
// - quaternion with w > 0 (w = 0: the first non-zero of x, y, z positive).
// Repeated eigenvalues leave the axes within their eigenspace arbitrary; Sigma is still reproduced.
// An eigenvalue that round-off made non-positive (a singular Sigma) becomes the smallest normal
// double, so the scale stays finite and positive.
ScaleRotation scale_rotation_from_covariance(const Mat3& covariance_m2);

// The canonical sign of a quaternion (see above); q and -q are the same rotation.
Eigen::Quaterniond canonical_quaternion(const Eigen::Quaterniond& q);

// Symmetric square root Sigma^(1/2) (1-sigma ellipsoid axes scaled by the standard deviations).
Mat3 covariance_sqrt(const Mat3& covariance_m2);

}  // namespace gsph
