// refinement_hydrostatic: the hydrostatic column at 8, 10, 12 and 14 particles across.
#include <algorithm>
#include <cmath>
#include <string>

#include "validation/case_files.h"
#include "validation/ensemble.h"
#include "validation/hydrostatic.h"
#include "validation/refinement.h"
#include "validation/refinement_cases.h"

namespace gsph::validation {

CaseResult run_refinement_hydrostatic(const CaseOptions& options) {
  CaseResult r;
  r.name = "refinement_hydrostatic";
  const double half_width_m = 0.05;  // the column is 0.1 m across (cases/hydrostatic.json)
  const double case_radius_m = 0.005, case_max_dt_s = 1e-3;
  RefinementStudy study;
  std::vector<double> at_case_resolution;
  for (int across : {8, 10, 12, 14}) {
    const double radius = half_width_m / across;
    // The same explicit-viscosity stability margin at every radius: dt <= 0.125 (h/2)^2 / nu.
    const double max_dt = case_max_dt_s * std::min(1.0, (radius / case_radius_m) * (radius / case_radius_m));
    const sim::CaseSettings settings = load_shipped_case(
        "hydrostatic", {exact_assignment("fluid.particle_radius_m", radius),
                        exact_assignment("time.max_dt_s", max_dt)});
    const HydrostaticMetrics m = measure_hydrostatic(settings, "");
    study.points.push_back({radius, m.pressure_l2_error_percent});
    if (across == 10) {
      // Two more starts (1e-9 of the spacing) measure the error's spread at the case's radius.
      at_case_resolution.push_back(m.pressure_l2_error_percent);
      const unsigned first = 3 * ensemble_member() + 1;
      for (unsigned seed = first; seed < first + 2; ++seed)
        at_case_resolution.push_back(measure_hydrostatic(settings, "", seed).pressure_l2_error_percent);
    }
  }
  const double relative_band = relative_noise_band(at_case_resolution);
  study.quantity = "pressure_l2_error_percent";
  study.resolution_name = "particle_radius_m";
  study.expected_order = 0;
  study.band = order_change_bound(study.points, std::vector<double>(study.points.size(), relative_band));
  study.expected_source =
      "0: at a fixed h / 2r the SPH gradient keeps its lattice bias (first moment 1.020, "
      "kernel_moments) at every resolution, so the error tends to a constant";
  study.band_source = "3 standard deviations of the error over 3 starts at 10 across, carried "
                      "through the fit";
  study.converged_limit = 2.0;
  study.converged_limit_source = "the hydrostatic case's 2 % (its pressure check)";
  study.relative_noise = relative_band;
  add_refinement(r, study, options.report_dir);
  r.report("pressure_l2_error_percent.relative_spread_at_10_across", relative_band,
           "3 sample standard deviations / mean, 3 starts");
  return r;
}

}  // namespace gsph::validation
