// Convergence under refinement: an error measured at several resolutions, the order fitted to it
// (error ~ resolution^order) and the check that it lies within a stated band of the order theory
// expects (docs/validation.md#refinement).
#pragma once
#include <string>
#include <vector>

#include "validation/case_result.h"

namespace gsph::validation {

struct RefinementPoint {
  double resolution = 0;  // a length that shrinks under refinement (particle radius, time step)
  double error = 0;       // > 0
};

// Least-squares slope of ln(error) against ln(resolution); NaN for fewer than two points or a
// non-positive value.
double fitted_order(const std::vector<RefinementPoint>& points);

// The largest change of the fitted order when each ln(error_m) moves by at most eps_m: the
// least-squares slope is sum w_m ln(error_m) with w_m = (x_m - mean x) / sum (x - mean x)^2.
double order_change_bound(const std::vector<RefinementPoint>& points, const std::vector<double>& eps);

// A measured spread as a relative band on every ln(error): the noise band of the values
// (ensemble.h: 3 sample standard deviations) over their mean.
double relative_noise_band(const std::vector<double>& values);

struct RefinementStudy {
  std::string quantity;     // metric prefix, e.g. "pressure_l2_error_percent"
  std::string resolution_name;  // e.g. "particle_radius_m"
  std::vector<RefinementPoint> points;
  double expected_order = 0;
  double band = 0;          // |fitted - expected| <= band
  std::string expected_source;  // why that order (theory)
  std::string band_source;      // where the band comes from
};

// Adds one reported row per point, the fitted order as a check against the expected one, and
// writes <report_dir>/<case>_<quantity>.csv (resolution,error) when report_dir is set.
void add_refinement(CaseResult& result, const RefinementStudy& study, const std::string& report_dir);

}  // namespace gsph::validation
