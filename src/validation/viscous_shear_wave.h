// Validation case `viscous_shear_wave`: the decay of a shear wave v_x = U cos(k z) e^{-nu k^2 t}
// in a free block of fluid without gravity (cases/viscous_shear_wave.json), an exact solution of
// the incompressible Navier-Stokes equations whose rate checks the viscous force
// (docs/validation.md#viscous_shear_wave).
#pragma once
#include <string>
#include <vector>

#include "validation/case_result.h"

namespace gsph::validation {

// The particles whose amplitude is measured: those whose start lies at least these many lattice
// spacings (2r) inside every face of the fluid block.
struct ShearWaveCore {
  double x_margin_spacings = 0;
  double y_margin_spacings = 0;
  double z_margin_spacings = 0;
};

struct ShearWaveMetrics {
  double fitted_rate_1_s = 0;      // -slope of the least-squares line through ln A(t_n)
  double first_step_rate_1_s = 0;  // (A(0) - A(dt)) / (A(0) dt): the viscous operator alone
  double continuum_rate_1_s = 0;   // nu k^2
  double lattice_rate_1_s = 0;     // the SPH rate on the lattice (shear_mode_lattice_rate.h)
  double expected_rate_1_s = 0;    // that rate under explicit Euler at the case's dt
  double face_shift_bound = 0;     // first-order bound on the faces' relative shift of the rate
  double final_amplitude_ratio = 0;   // A(T) / A(0)
  double max_log_fit_residual = 0;    // max_n |ln A(t_n) - fitted line|
  double max_core_displacement_over_r = 0;  // largest displacement of a core particle / r
  double max_momentum_change_per_step = 0;  // max_n |P_n - P_{n-1}| / sum m |v_n|, whole block
  int core_particles = 0;
  long steps = 0;
  std::vector<double> time_s;         // t_n, n = 0 (the start) .. steps
  std::vector<double> log_amplitude;  // ln A(t_n)
};

// The shear mode's velocity amplitude U (m/s): its largest displacement U / lambda stays far
// below r, so the lattice stays the lattice of the rate's derivation.
constexpr double kShearWaveAmplitude_m_s = 1e-3;

// Runs cases/viscous_shear_wave.json with `overrides` (--set assignments) from the shear mode of
// one wavelength across the block's height, measuring A(t) over each core.
std::vector<ShearWaveMetrics> measure_viscous_shear_wave(const std::vector<std::string>& overrides,
                                                         const std::vector<ShearWaveCore>& cores);

CaseResult run_viscous_shear_wave(const CaseOptions& options);

}  // namespace gsph::validation
