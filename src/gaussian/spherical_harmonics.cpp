// Spherical-harmonics basis and colour evaluation with the 3DGS constants (see the header).
#include "gaussian/spherical_harmonics.h"

#include <algorithm>

#include "core/errors.h"

namespace gsph::gaussian {
namespace {

// Normalisation constants of the real SH, as printed in the 3DGS reference code (forward.cu):
// C1 = sqrt(3/(4 pi)); C2, C3 the l = 2, 3 constants with the reference code's signs.
constexpr double kShC1 = 0.4886025119029199;
constexpr double kShC2[5] = {1.0925484305920792, -1.0925484305920792, 0.31539156525252005,
                             -1.0925484305920792, 0.5462742152960396};
constexpr double kShC3[7] = {-0.5900435899266435, 2.890611442640554, -0.4570457994644658,
                             0.3731763325901154,  -0.4570457994644658, 1.445305721320277,
                             -0.5900435899266435};

template <class T>
std::array<T, kMaxShCoefficients> basis_impl(int degree, T x, T y, T z) {
  GSPH_CHECK(degree >= 0 && degree <= kMaxShDegree, "SH degree must be 0..3");
  std::array<T, kMaxShCoefficients> b{};
  b[0] = T(kShC0);
  if (degree < 1) return b;
  b[1] = -T(kShC1) * y;
  b[2] = T(kShC1) * z;
  b[3] = -T(kShC1) * x;
  if (degree < 2) return b;
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, yz = y * z, xz = x * z;
  b[4] = T(kShC2[0]) * xy;
  b[5] = T(kShC2[1]) * yz;
  b[6] = T(kShC2[2]) * (T(2) * zz - xx - yy);
  b[7] = T(kShC2[3]) * xz;
  b[8] = T(kShC2[4]) * (xx - yy);
  if (degree < 3) return b;
  b[9] = T(kShC3[0]) * y * (T(3) * xx - yy);
  b[10] = T(kShC3[1]) * xy * z;
  b[11] = T(kShC3[2]) * y * (T(4) * zz - xx - yy);
  b[12] = T(kShC3[3]) * z * (T(2) * zz - T(3) * xx - T(3) * yy);
  b[13] = T(kShC3[4]) * x * (T(4) * zz - xx - yy);
  b[14] = T(kShC3[5]) * z * (xx - yy);
  b[15] = T(kShC3[6]) * x * (xx - T(3) * yy);
  return b;
}

}  // namespace

std::array<float, kMaxShCoefficients> sh_basis(int degree, const Eigen::Vector3f& d) {
  return basis_impl<float>(degree, d.x(), d.y(), d.z());
}

std::array<double, kMaxShCoefficients> sh_basis(int degree, const Vec3& d) {
  return basis_impl<double>(degree, d.x(), d.y(), d.z());
}

Eigen::Vector3f sh_to_color(int degree, const float* coeffs, const Eigen::Vector3f& direction) {
  const std::array<float, kMaxShCoefficients> b = sh_basis(degree, direction);
  const int count = sh_coefficient_count(degree);
  Eigen::Vector3f sum(0.0f, 0.0f, 0.0f);
  for (int k = 0; k < count; ++k)
    sum += b[k] * Eigen::Vector3f(coeffs[3 * k], coeffs[3 * k + 1], coeffs[3 * k + 2]);
  sum.array() += 0.5f;
  return sum.cwiseMax(0.0f);
}

Eigen::Vector3f sh_to_color(int degree, const float* coeffs, const Vec3& direction) {
  return sh_to_color(degree, coeffs, Eigen::Vector3f(direction.cast<float>()));
}

Eigen::Vector3f sh_dc_from_color(const Eigen::Vector3f& color) {
  return (color.array() - 0.5f) / float(kShC0);
}

}  // namespace gsph::gaussian
