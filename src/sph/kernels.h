// SPH smoothing kernels with compact support radius h (docs/design.md#lattice: h = 4r): cubic
// spline and Wendland C2, value and gradient. Normalised so that the integral of W over R^3 is 1.
#pragma once
#include <cmath>
#include <numbers>
#include <string>

#include "core/enum_names.h"
#include "core/types.h"

namespace gsph::sph {

enum class KernelType { cubic_spline, wendland_c2 };

// The case-file names of the kernel types.
inline constexpr EnumName<KernelType> kKernelNames[] = {{"cubic_spline", KernelType::cubic_spline},
                                                        {"wendland_c2", KernelType::wendland_c2}};
inline const char* kernel_name(KernelType type) { return name_of(kKernelNames, type); }

class Kernel {
 public:
  Kernel(KernelType type, double support_radius_m);

  KernelType type() const { return type_; }
  double support_radius_m() const { return h_; }
  double value_at_zero() const { return w_zero_; }

  // W(|r|, h) in 1/m^3; zero for |r| >= h.
  double value(double distance_m) const {
    const double q = distance_m / h_;
    if (q >= 1.0) return 0.0;
    if (type_ == KernelType::cubic_spline) {
      // Monaghan 1992 cubic spline in SPlisHSPlasH's support-radius form, sigma = 8/(pi h^3).
      if (q <= 0.5) return sigma_ * (6.0 * q * q * (q - 1.0) + 1.0);
      const double f = 1.0 - q;
      return sigma_ * 2.0 * f * f * f;
    }
    // Wendland 1995 C2 in 3D, sigma = 21/(2 pi h^3).
    const double f = 1.0 - q;
    return sigma_ * f * f * f * f * (1.0 + 4.0 * q);
  }

  // grad_i W(x_i - x_j): the gradient with respect to x_i, given r_ij = x_i - x_j. It points along
  // r_ij times dW/dr < 0, i.e. from i towards j. Zero at r = 0 and for |r| >= h.
  Vec3 gradient(const Vec3& r_ij) const { return gradient(r_ij, r_ij.norm()); }

  // The same with |r_ij| already known (the pair tables take each distance once). Forced inline:
  // GCC otherwise calls it once per pair there.
  [[gnu::always_inline]] Vec3 gradient(const Vec3& r_ij, double distance_m) const {
    if (distance_m <= 1e-12 * h_) return Vec3::Zero();
    return pair_terms(distance_m).gradient_over_distance * r_ij;
  }

  // W(r) and (dW/dr) / r at one distance: grad_i W = gradient_over_distance * r_ij.
  struct PairTerms {
    double value;
    double gradient_over_distance;  // 1/m^5
  };

  // The form the pair tables evaluate once per pair; it equals value() and derivative() / r to
  // round-off. The factor q / r = 1/h removes two of derivative()'s three divisions (the cubic
  // spline's outer part keeps one; at q = 0 its value is not selected).
  [[gnu::always_inline]] PairTerms pair_terms(double distance_m) const {
    const double q = distance_m * inverse_h_;
    if (q >= 1.0) return {0.0, 0.0};
    const double f = 1.0 - q;
    if (type_ == KernelType::cubic_spline) {
      const bool inner = q <= 0.5;
      const double inner_w = sigma_ * (6.0 * q * q * (q - 1.0) + 1.0);
      const double outer_w = sigma_ * 2.0 * f * f * f;
      const double inner_g = gradient_scale_ * (3.0 * q - 2.0);  // 6 sigma q (3q - 2) / (h r)
      const double outer_g = -gradient_scale_ * f * f / q;       // -6 sigma (1 - q)^2 / (h r)
      return {inner ? inner_w : outer_w, inner ? inner_g : outer_g};
    }
    const double f3 = f * f * f;  // Wendland: -20 sigma q (1 - q)^3 / (h r)
    return {sigma_ * f3 * f * (1.0 + 4.0 * q), -gradient_scale_ * f3};
  }

  // dW/dr at q = r/h (1/m^4).
  double derivative(double q) const {
    if (q >= 1.0) return 0.0;
    if (type_ == KernelType::cubic_spline) {
      if (q <= 0.5) return sigma_ * 6.0 * q * (3.0 * q - 2.0) / h_;
      const double f = 1.0 - q;
      return -sigma_ * 6.0 * f * f / h_;
    }
    const double f = 1.0 - q;
    return -sigma_ * 20.0 * q * f * f * f / h_;
  }

 private:
  KernelType type_;
  double h_;
  double inverse_h_;
  double sigma_;
  double gradient_scale_;  // sigma / h^2 times 6 (cubic spline) or 20 (Wendland C2)
  double w_zero_;
};

}  // namespace gsph::sph
