// Real spherical harmonics of degree 0-3 in the basis order, signs and constants of the 3D Gaussian
// Splatting reference code (Kerbl et al. 2023, forward.cu computeColorFromSH), and the view-dependent
// colour they encode: colour = sum_k basis_k(direction) * coeff_k + 0.5, clamped below at 0.
#pragma once
#include <Eigen/Dense>
#include <array>

#include "core/types.h"

namespace gsph::gaussian {

inline constexpr int kMaxShDegree = 3;
inline constexpr int kMaxShCoefficients = 16;  // (kMaxShDegree + 1)^2

// Y_0^0 = 1 / (2 sqrt(pi)); a DC coefficient c0 gives colour C0 * c0 + 0.5.
inline constexpr double kShC0 = 0.28209479177387814;

// Coefficients per colour channel for a degree: (degree + 1)^2.
constexpr int sh_coefficient_count(int degree) { return (degree + 1) * (degree + 1); }

// The basis values Y_k(direction), k = 0..(degree+1)^2-1, in the 3DGS order:
//   k = 0: l=0;  k = 1..3: -C1 y, C1 z, -C1 x;  k = 4..8: l=2 (xy, yz, 3z^2-1, xz, x^2-y^2);
//   k = 9..15: l=3 (m = -3..3).  Entries beyond the degree are set to 0.
// `unit_direction` must have length 1 (the basis is a polynomial; it is not normalised here).
// The basis is orthonormal over the unit sphere (validation/gaussian/spherical_harmonics_test.cpp).
std::array<float, kMaxShCoefficients> sh_basis(int degree, const Eigen::Vector3f& unit_direction);
std::array<double, kMaxShCoefficients> sh_basis(int degree, const Vec3& unit_direction);

// View-dependent colour of one Gaussian. `coeffs` is [(degree+1)^2][3] floats, DC first, each
// coefficient R,G,B (ParticleSet::sh_coefficients + i * (degree+1)^2 * 3). `unit_direction` points
// from the camera centre to the Gaussian. Result: sum basis*coeff + 0.5, each channel max(0, .);
// no upper clamp (the rasteriser leaves that to the image output, as 3DGS does).
Eigen::Vector3f sh_to_color(int degree, const float* coeffs, const Eigen::Vector3f& unit_direction);
Eigen::Vector3f sh_to_color(int degree, const float* coeffs, const Vec3& unit_direction);

// DC coefficient that renders as `color` for every direction (inverse of the degree-0 case,
// as 3DGS's RGB2SH): (color - 0.5) / C0.
Eigen::Vector3f sh_dc_from_color(const Eigen::Vector3f& color);

}  // namespace gsph::gaussian
