// refinement_viscous: the viscous shear wave at 14, 20 and 28 particles per wavelength.
#include <cmath>
#include <numbers>
#include <string>

#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/refinement.h"
#include "validation/refinement_cases.h"
#include "validation/shear_mode_lattice_rate.h"
#include "validation/viscous_shear_wave.h"

namespace gsph::validation {

CaseResult run_refinement_viscous(const CaseOptions& options) {
  CaseResult r;
  r.name = "refinement_viscous";
  const double wavelength_m = 0.2;  // the block's height in cases/viscous_shear_wave.json
  const double k = 2 * std::numbers::pi / wavelength_m;
  // The first step's rate in the core is the SPH operator itself, lambda to 2^-24 (float pair
  // gradients; viscous_shear_wave); the fitted rate adds the faces' shift and the run's motion.
  constexpr double kFirstStepRelativeError = 6e-8;
  RefinementStudy first_step, fitted, lattice;
  std::vector<double> round_off;  // per point: bound on the change of ln(error) by the 2^-24
  double limit = 0;
  for (int per_wavelength : {14, 20, 28}) {
    const double radius = wavelength_m / (2.0 * per_wavelength);
    const std::string set_r = exact_assignment("fluid.particle_radius_m", radius);
    const sim::CaseSettings settings = load_shipped_case("viscous_shear_wave", {set_r});
    // The case's core (1.5 wavelengths from the x faces, 3h from y, h from z) in spacings.
    const ShearWaveCore core{1.5 * per_wavelength, 6, 2};
    const ShearWaveMetrics m = measure_viscous_shear_wave({set_r}, {core})[0];
    const double nu_k2 = m.continuum_rate_1_s;
    // The long-wave limit c = lim lambda / (nu k^2) as k h -> 0 at a fixed h / 2r: the constant
    // SPH at a fixed neighbour count converges to (scale-free, so one value for every radius).
    const ShearModeLattice long_wave{settings.fluid.kernel, sim::support_radius_m(settings.fluid),
                                     radius, settings.fluid.kinematic_viscosity_m2_s, 1e-3 * k};
    limit = shear_mode_lattice_rate_1_s(long_wave) /
            (long_wave.kinematic_viscosity_m2_s * std::pow(long_wave.wavenumber_1_m, 2));
    const double first_error = std::abs(m.first_step_rate_1_s / nu_k2 - limit);
    first_step.points.push_back({radius, first_error});
    round_off.push_back(kFirstStepRelativeError * m.lattice_rate_1_s / nu_k2 / first_error);
    // Without explicit Euler's known factor, so that only the faces and the motion remain.
    const double fitted_operator_rate = m.fitted_rate_1_s * m.lattice_rate_1_s / m.expected_rate_1_s;
    fitted.points.push_back({radius, std::abs(fitted_operator_rate / nu_k2 - limit)});
    lattice.points.push_back({radius, std::abs(m.lattice_rate_1_s / nu_k2 - limit)});
  }
  r.report("long_wave_limit", limit, "lattice sum at k h -> 0 (h = 2 spacings): lambda / (nu k^2)");
  const double lattice_order = fitted_order(lattice.points);
  first_step.quantity = "first_step_rate_over_nu_k2_minus_long_wave_limit";
  first_step.resolution_name = "particle_radius_m";
  first_step.expected_order = 2;
  first_step.band = std::abs(lattice_order - 2) + order_change_bound(first_step.points, round_off);
  first_step.expected_source =
      "2: the lattice operator's symbol is even in k, lambda / (nu k^2) = c + a (k h)^2 + O((k h)^4)";
  first_step.band_source = "the O((k h)^4) terms over these k h (the closed-form lattice sum's own "
                           "order minus 2) plus the 2^-24 of the float pair gradients";
  add_refinement(r, first_step, options.report_dir);
  r.report("lattice_sum.fitted_order", lattice_order,
           "the same error of the closed-form lattice rate (shear_mode_lattice_rate.h)");
  for (const RefinementPoint& p : fitted.points)
    r.report("fitted_rate_over_nu_k2_minus_long_wave_limit.particle_radius_m_" +
                 std::to_string(p.resolution).substr(0, 8),
             p.error, "the whole run's fitted rate, explicit Euler's factor removed");
  r.report("fitted_rate_over_nu_k2_minus_long_wave_limit.fitted_order", fitted_order(fitted.points),
           "includes the faces' shift of the rate (viscous_shear_wave), not resolved by this fit");
  return r;
}

}  // namespace gsph::validation
