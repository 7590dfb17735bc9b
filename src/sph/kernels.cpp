#include "sph/kernels.h"

#include "core/errors.h"

namespace gsph::sph {

Kernel::Kernel(KernelType type, double support_radius_m)
    : type_(type), h_(support_radius_m), inverse_h_(1.0 / support_radius_m) {
  GSPH_CHECK(support_radius_m > 0, "the case reader accepts only positive support radii");
  const double h3 = h_ * h_ * h_;
  sigma_ = type == KernelType::cubic_spline ? 8.0 / (std::numbers::pi * h3)
                                             : 21.0 / (2.0 * std::numbers::pi * h3);
  gradient_scale_ = (type == KernelType::cubic_spline ? 6.0 : 20.0) * sigma_ / (h_ * h_);
  w_zero_ = value(0.0);
}

}  // namespace gsph::sph
