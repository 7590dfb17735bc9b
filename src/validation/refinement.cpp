#include "validation/refinement.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.h"
#include "validation/ensemble.h"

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
  result.near(study.quantity + ".fitted_order", fitted_order(study.points), study.expected_order,
              study.band,
              "expected: " + study.expected_source + "; band: " + study.band_source +
                  " (docs/validation.md#refinement)");
  if (!report_dir.empty())
    io::write_file_atomically(
        report_dir + "/" + result.name + "_" + study.quantity + ".csv", csv.str());
}

}  // namespace gsph::validation
