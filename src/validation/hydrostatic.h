// Validation cases `hydrostatic*`: a liquid column at rest under gravity (cases/hydrostatic.json,
// Akinci 2012 walls; with water's viscosity; with the default and with the paper's configuration). After settling the interior pressure must match
// rho0 |g| (H_s - z), the column keep its volume and the fluid come to rest.
#pragma once
#include <string>

#include "sim/case_settings.h"
#include "validation/case_result.h"

namespace gsph::validation {

struct HydrostaticMetrics {
  double pressure_l2_error_percent = 0;     // interior particles, relative L2, settled pressure
  double last_step_pressure_l2_error_percent = 0;  // the same, raw pressure of the last step
  double final_density_error_percent = 0;   // the last density solve's average error
  double height_change_percent = 0;         // |H_s - H_s(t = 0)| / H_s(t = 0)
  double late_to_early_kinetic_energy = 0;  // mean KE of the last quarter / of the first quarter
  double final_max_speed_m_s = 0;
  double speed_limit_m_s = 0;               // 1e-3 sqrt(|g| H0)
  double settled_height_m = 0;    // H_s: where the interpolated density falls to rho0 / 2
  double initial_surface_m = 0;   // the same on the initial lattice
  double top_layer_height_m = 0;  // mean height of the top layer + r
  int interior_particles = 0;
  // Over the last second of the run (docs/validation.md#hydrostatic):
  double end_mean_max_speed_m_s = 0;   // mean of the per-step largest speed
  double end_peak_max_speed_m_s = 0;   // its largest value
  double end_mean_density_error_after_step_percent = 0;  // mean compression of the state left
  double end_peak_particle_compression_percent = 0;      // largest (rho_i - rho0) / rho0
};

// The rest criterion for the case's column: 1e-3 sqrt(|g| H0), H0 the fluid block's height
// (docs/validation.md#hydrostatic).
double hydrostatic_speed_limit_m_s(const sim::CaseSettings& settings);

// `overrides` are --set assignments applied to cases/hydrostatic.json (e.g. another boundary).
HydrostaticMetrics measure_hydrostatic(const std::vector<std::string>& overrides,
                                       const std::string& plot_csv_path);
// perturbation_seed > 0 moves every initial coordinate by a uniform random 1e-9 of the spacing;
// 0 starts as the current noise-ensemble member (validation/ensemble.h).
HydrostaticMetrics measure_hydrostatic(const sim::CaseSettings& settings,
                                       const std::string& plot_csv_path,
                                       unsigned perturbation_seed = 0);

// The case's rows for a column run with `settings` (cases/hydrostatic.json with changes); the end
// speed of one run is a check only with judge_rest_speed (else reported: it samples chaos).
CaseResult hydrostatic_result(const std::string& name, const sim::CaseSettings& settings,
                              const CaseOptions& options, bool judge_rest_speed);
// cases/hydrostatic.json (viscous liquid, Akinci walls).
CaseResult run_hydrostatic(const CaseOptions& options);
// The case's end state over three starts (one unperturbed, two moved by 1e-9 of the spacing).
CaseResult run_hydrostatic_ensemble(const CaseOptions& options);
// The same with water's viscosity, nu = 1e-6 m^2/s.
CaseResult run_hydrostatic_water(const CaseOptions& options);
// The same column with cases/default.json's fluid, time step, solver and boundary model.
CaseResult run_hydrostatic_default_configuration(const CaseOptions& options);
// The same column with cases/paper.json's (the paper's AABB clamp and fixed dt).
CaseResult run_hydrostatic_paper_configuration(const CaseOptions& options);

}  // namespace gsph::validation
