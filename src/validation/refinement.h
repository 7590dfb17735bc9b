// Convergence under refinement: an error measured at several resolutions, the order fitted to it
// (error ~ resolution^order) and the check that it lies within a stated band of the order theory
// expects (docs/validation.md#refinement).
#pragma once
#include <limits>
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
  // An error that tends to a constant (SPH at a fixed h / 2r, a model error against an experiment):
  // instead of the order, E_inf + its uncertainty (error_model.h) plus the measured noise
  // relative_noise * E at the finest point must stay within converged_limit. NaN: the order check.
  double converged_limit = std::numeric_limits<double>::quiet_NaN();
  std::string converged_limit_source;
  double relative_noise = 0;
};

// Adds one reported row per point, the fitted order as a check against the expected one (or, with
// a converged_limit, reported, and the error model's rows with its bound as the check), and writes
// <report_dir>/<case>_<quantity>.csv (resolution,error) when report_dir is set.
void add_refinement(CaseResult& result, const RefinementStudy& study, const std::string& report_dir);

}  // namespace gsph::validation
