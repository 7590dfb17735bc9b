// refinement_dam_break: the Martin & Moyce dam break at 15, 20 and 30 particles across.
#include <cmath>
#include <string>

#include "validation/dam_break.h"
#include "validation/ensemble.h"
#include "validation/refinement.h"
#include "validation/refinement_cases.h"

namespace gsph::validation {

CaseResult run_refinement_dam_break(const CaseOptions& options) {
  CaseResult r;
  r.name = "refinement_dam_break";
  const int levels[] = {15, 20, 30};
  RefinementStudy front, height;
  std::vector<double> front_at_20, height_at_20;
  for (int across : levels) {
    const DamBreakMetrics m = measure_dam_break(across, "");
    const double radius = kDamBreakColumnWidth_m / (2.0 * across);
    front.points.push_back({radius, m.rms_relative_T_error});
    height.points.push_back({radius, m.rms_H_error});
    if (across != 20) continue;
    // Two more starts (1e-9 of the spacing) measure the errors' spread at 20 across.
    front_at_20 = {m.rms_relative_T_error};
    height_at_20 = {m.rms_H_error};
    for (unsigned k = 1; k <= 2; ++k) {
      const ScopedEnsembleMember member(3 * ensemble_member() + k);
      const DamBreakMetrics perturbed = measure_dam_break(across, "");
      front_at_20.push_back(perturbed.rms_relative_T_error);
      height_at_20.push_back(perturbed.rms_H_error);
    }
  }
  auto finish = [&](RefinementStudy& study, const std::vector<double>& spread_sample,
                    const std::string& quantity, double limit, const std::string& limit_source) {
    const double relative_band = relative_noise_band(spread_sample);
    study.quantity = quantity;
    study.resolution_name = "particle_radius_m";
    study.expected_order = 0;
    study.band = order_change_bound(study.points, std::vector<double>(study.points.size(), relative_band));
    study.expected_source =
        "0: the error against the experiment is set by the gate's opening and the experiment's "
        "scatter, not by the resolution, and SPH at a fixed h / 2r tends to a constant";
    study.band_source = "3 standard deviations over 3 starts at 20 across, carried through the fit";
    study.converged_limit = limit;
    study.converged_limit_source = limit_source;
    study.relative_noise = relative_band;
    add_refinement(r, study, options.report_dir);
    r.report(quantity + ".relative_spread_at_20_across", relative_band,
             "3 sample standard deviations / mean, 3 starts");
  };
  finish(front, front_at_20, "rms_relative_T_error_no_shift", 0.10, "the dam_break case's 10 %");
  finish(height, height_at_20, "rms_H_error", 0.05, "the dam_break case's 0.05");
  return r;
}

}  // namespace gsph::validation
