#include "gaussian/sh_rotation.h"

#include "gaussian/spherical_harmonics.h"

namespace gsph::gaussian {

Mat3 rotation_of_deformation(const Mat3& deformation) {
  const Eigen::JacobiSVD<Mat3> svd(deformation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 w = svd.matrixU();
  const Mat3& v = svd.matrixV();
  // W V^T is orthogonal; if it is a reflection, flip the axis of the smallest singular value
  // (the closest proper rotation, as in the Kabsch algorithm).
  if ((w * v.transpose()).determinant() < 0) w.col(2) = -w.col(2);
  return w * v.transpose();
}

Vec3 rest_frame_direction(const Mat3& deformation, const Vec3& unit_direction) {
  return rotation_of_deformation(deformation).transpose() * unit_direction;
}

Eigen::Vector3f sh_to_color_with_flow(int degree, const float* coeffs, const Mat3& deformation,
                                      const Vec3& unit_direction) {
  // R^T keeps unit length; normalise away the round-off since the basis assumes |d| = 1.
  return sh_to_color(degree, coeffs, rest_frame_direction(deformation, unit_direction).normalized());
}

}  // namespace gsph::gaussian
