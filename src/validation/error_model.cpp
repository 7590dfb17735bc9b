#include "validation/error_model.h"

#include <algorithm>
#include <cmath>

namespace gsph::validation {

ErrorModel fit_error_model(const std::vector<RefinementPoint>& points) {
  ErrorModel model;
  if (points.size() < 3) return model;
  std::vector<RefinementPoint> sorted = points;
  std::sort(sorted.begin(), sorted.end(),
            [](const RefinementPoint& a, const RefinementPoint& b) { return a.resolution < b.resolution; });
  const RefinementPoint &fine = sorted[0], &medium = sorted[1], &coarse = sorted[2];
  if (!(fine.resolution > 0) || medium.resolution == fine.resolution || coarse.resolution == medium.resolution)
    return model;
  const double r21 = medium.resolution / fine.resolution, r32 = coarse.resolution / medium.resolution;
  const double e21 = medium.error - fine.error, e32 = coarse.error - medium.error;
  if (e21 == 0 || e32 == 0) return model;
  model.oscillatory = e32 / e21 < 0;
  if (model.oscillatory) return model;
  // Celik et al. Eqs. 3a-3c with s = 1, solved for p directly: with E = E_inf + C h^p,
  // e32 / e21 = r21^p (r32^p - 1) / (r21^p - 1), which rises from ln r32 / ln r21 (p -> 0) without
  // bound, so a converging p > 0 exists exactly when the ratio is above that limit. Bisection.
  const double ratio = e32 / e21;
  auto shape = [&](double p) { return std::pow(r21, p) * (std::pow(r32, p) - 1) / (std::pow(r21, p) - 1); };
  if (!(ratio > std::log(r32) / std::log(r21))) return model;
  double low = 1e-9, high = 50;
  if (shape(high) < ratio) return model;
  for (int k = 0; k < 200 && high - low > 1e-13 * high; ++k) {
    const double mid = 0.5 * (low + high);
    (shape(mid) < ratio ? low : high) = mid;
  }
  const double p = 0.5 * (low + high);
  const double growth = std::pow(r21, p);
  model.order = p;
  model.extrapolated = (growth * fine.error - medium.error) / (growth - 1);  // Eq. 4
  model.uncertainty = 1.25 * std::abs(e21) / (growth - 1);                 // Eq. 5, times |E1|
  model.determined = true;
  return model;
}

}  // namespace gsph::validation
