#include "gaussian/sh_rotation.h"

#include <cmath>
#include <limits>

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

namespace {

// M with basis(R^T d) = basis(d) M for every unit d: the SH of degree <= 3 span a space that
// rotations map onto itself, so a least-squares fit over more directions than coefficients is
// exact to rounding. 32 directions on a golden spiral cover the sphere evenly.
Eigen::MatrixXd sh_rotation_matrix(int degree, const Mat3& rotation) {
  const int count = sh_coefficient_count(degree);
  constexpr int kDirections = 32;
  Eigen::MatrixXd at_d(kDirections, count), at_turned_d(kDirections, count);
  for (int s = 0; s < kDirections; ++s) {
    const double z = 1 - (2 * s + 1) / double(kDirections);
    const double phi = 2.399963229728653 * s;  // golden angle, rad
    const Vec3 d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    const auto y = sh_basis(degree, d);
    const auto y_turned = sh_basis(degree, Vec3((rotation.transpose() * d).normalized()));
    for (int k = 0; k < count; ++k) {
      at_d(s, k) = y[k];
      at_turned_d(s, k) = y_turned[k];
    }
  }
  return at_d.colPivHouseholderQr().solve(at_turned_d);
}

void apply_sh_rotation_matrix(int degree, const Eigen::MatrixXd& m, float* coeffs) {
  const int count = sh_coefficient_count(degree);
  double turned[kMaxShCoefficients][3] = {};
  for (int n = 0; n < count; ++n)
    for (int k = 0; k < count; ++k)
      for (int c = 0; c < 3; ++c) turned[n][c] += m(n, k) * coeffs[3 * k + c];
  // The DC row of m is (1, 0, ..., 0) to rounding: keep the DC bits as they were.
  for (int n = 1; n < count; ++n)
    for (int c = 0; c < 3; ++c) coeffs[3 * n + c] = float(turned[n][c]);
}

}  // namespace

void bake_deformation_rotation_into_sh(ParticleSet& particles) {
  if (particles.deformation.empty()) return;
  if (particles.sh_degree >= 1) {
    const int degree = particles.sh_degree;
    const std::size_t block = 3 * std::size_t(particles.sh_coefficients_per_channel());
    // A scene turned as a whole has one deformation for all: reuse the matrix while F repeats.
    Mat3 last_deformation = Mat3::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::MatrixXd m;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const Mat3& f = particles.deformation[i];
      if (f != last_deformation) {
        m = sh_rotation_matrix(degree, rotation_of_deformation(f));
        last_deformation = f;
      }
      apply_sh_rotation_matrix(degree, m, &particles.sh_coefficients[i * block]);
    }
  }
  particles.deformation.clear();
}

}  // namespace gsph::gaussian
