#include "validation/refinement.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.h"
#include "validation/ensemble.h"
#include "validation/error_model.h"

namespace gsph::validation {

double fitted_order(const std::vector<RefinementPoint>& points) {
  if (points.size() < 2) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const RefinementPoint& p : points) {
    if (!(p.resolution > 0) || !(p.error > 0)) return std::nan("");
    const double x = std::log(p.resolution), y = std::log(p.error);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = static_cast<double>(points.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double order_change_bound(const std::vector<RefinementPoint>& points, const std::vector<double>& eps) {
  double mean_x = 0;
  for (const RefinementPoint& p : points) mean_x += std::log(p.resolution) / points.size();
  double sxx = 0;
  for (const RefinementPoint& p : points) sxx += std::pow(std::log(p.resolution) - mean_x, 2);
  double bound = 0;
  for (std::size_t m = 0; m < points.size(); ++m)
    bound += std::abs(std::log(points[m].resolution) - mean_x) / sxx * eps.at(m);
  return bound;
}

double relative_noise_band(const std::vector<double>& values) {
  double mean = 0;
  for (double e : values) mean += e / values.size();
  return noise_band_from_members(values) / mean;
}

namespace {

// E_inf + C h^p through the three finest points (error_model.h). The bound on the converged error:
// E_inf + its GCI + the noise at the finest point; where the model has no converging p (the
// differences oscillate or do not shrink), the largest of the three errors + the noise instead.
void add_error_model_rows(CaseResult& result, const RefinementStudy& study) {
  const std::string k = study.quantity + ".";
  result.report(k + "fitted_order", fitted_order(study.points),
                "power-law slope, for the record: an error that tends to a constant has no order");
  const ErrorModel model = fit_error_model(study.points);
  const auto by_resolution = [](const RefinementPoint& a, const RefinementPoint& b) {
    return a.resolution < b.resolution;
  };
  const double finest =
      std::min_element(study.points.begin(), study.points.end(), by_resolution)->error;
  double largest = 0;
  for (const RefinementPoint& p : study.points) largest = std::max(largest, p.error);
  const double noise = study.relative_noise * finest;
  result.report(k + "model_converges", model.determined ? 1 : 0,
                "1: E_inf + C h^p with p > 0 fits the three finest points (Celik et al. 2008)");
  result.report(k + "model_order", model.order, "the observed p of E_inf + C h^p");
  result.report(k + "extrapolated", model.extrapolated, "E_inf, Richardson from the finest pair");
  result.report(k + "model_uncertainty", model.uncertainty, "Roache's GCI of the finest point, 1.25 |E1 - E2| / (r^p - 1)");
  const double bound = model.determined ? model.extrapolated + model.uncertainty + noise : largest + noise;
  result.at_most(k + "converged_error_bound", bound, study.converged_limit,
                 "E_inf + GCI + the noise at the finest point (else the largest error + noise) within " +
                     study.converged_limit_source + " (docs/validation.md#refinement)");
}

}  // namespace

void add_refinement(CaseResult& result, const RefinementStudy& study, const std::string& report_dir) {
  std::ostringstream csv;
  csv << study.resolution_name << ',' << study.quantity << '\n' << std::setprecision(10);
  for (const RefinementPoint& p : study.points) {
    std::ostringstream name;
    name << study.quantity << '.' << study.resolution_name << '_' << std::setprecision(4)
         << p.resolution;
    result.report(name.str(), p.error, "measured at this resolution");
    csv << p.resolution << ',' << p.error << '\n';
  }
  if (std::isnan(study.converged_limit)) {
    result.near(study.quantity + ".fitted_order", fitted_order(study.points), study.expected_order,
                study.band,
                "expected: " + study.expected_source + "; band: " + study.band_source +
                    " (docs/validation.md#refinement)");
  } else {
    add_error_model_rows(result, study);
  }
  if (!report_dir.empty())
    io::write_file_atomically(
        report_dir + "/" + result.name + "_" + study.quantity + ".csv", csv.str());
}

}  // namespace gsph::validation
