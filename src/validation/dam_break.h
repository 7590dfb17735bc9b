// Validation case `dam_break`: the Martin & Moyce (1952) n^2 = 2 column collapse
// (cases/dam_break.json, a quasi-2D slab), compared with the experiment's surge-front and
// residual-column tables (validation/data/martin_moyce_1952.md) at two resolutions.
#pragma once
#include <string>
#include <vector>

#include "validation/case_result.h"

namespace gsph::validation {

constexpr double kDamBreakColumnWidth_m = 0.05715;  // a = 2.25 in (Martin & Moyce 1952)

struct DamBreakSeries {
  std::vector<double> t_s, front_m, height_m;  // per step
};

struct DamBreakMetrics {
  int particles_across = 0;           // a / (2r)
  double rms_relative_T_error = 0;    // no time shift, marks 2 <= Z <= 4.11
  double best_shift_T = 0;            // shift added to simulated T that minimises the RMS
  double rms_relative_T_error_shifted = 0;
  double rms_H_error = 0;             // tau <= 3.44, units of the initial height
  int front_marks = 0, height_marks = 0;
};

// Runs the case with a/(2r) = particles_across and writes <prefix>_front.csv (T,Z) and
// <prefix>_height.csv (tau,H) if prefix is not empty.
// configuration: empty for cases/dam_break.json's own, or a shipped case ("default", "paper")
// whose boundary model, viscosity, time step and solver run at this resolution
// (with_configuration_of).
DamBreakMetrics measure_dam_break(int particles_across, const std::string& csv_prefix,
                                  const std::string& configuration = "");

CaseResult run_dam_break(const CaseOptions& options);
CaseResult run_dam_break_default_configuration(const CaseOptions& options);
CaseResult run_dam_break_paper_configuration(const CaseOptions& options);

}  // namespace gsph::validation
