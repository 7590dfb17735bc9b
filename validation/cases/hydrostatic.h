// Validation case `hydrostatic`: a water column at rest in a box of Akinci 2012 boundary particles
// under gravity (cases/hydrostatic.json). After settling the interior pressure must match
// rho0 |g| (H_s - z), the column keep its volume and the fluid come to rest.
#pragma once
#include <string>

#include "sim/case_settings.h"
#include "validation/cases/case_result.h"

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
};

// The case's rest criterion, 1e-3 sqrt(|g| H0), H0 the fluid block's height
// (docs/validation.md#hydrostatic).
double hydrostatic_speed_limit_m_s(const sim::CaseSettings& settings);

// `overrides` are --set assignments applied to cases/hydrostatic.json (e.g. another boundary).
HydrostaticMetrics measure_hydrostatic(const std::vector<std::string>& overrides,
                                       const std::string& plot_csv_path);

CaseResult run_hydrostatic(const CaseOptions& options);

}  // namespace gsph::validation
