#include "validation/covariance_shear.h"

#include "gaussian/velocity_gradient.h"
#include "validation/covariance_lattice.h"
#include "validation/kernel_moments.h"

namespace gsph::validation {

namespace {

using gaussian::CovarianceIntegrator;
using gaussian::CovarianceSettings;
using gaussian::VelocityGradientForm;

constexpr double kShearRate_1_s = 2.0;
constexpr int kSteps = 100;
constexpr int kLatticePerAxis = 10;
constexpr double kSupportInSpacings = 2.0;  // h = 4r = 2 dx (docs/design.md#lattice)

Mat3 shear_gradient() {
  Mat3 l = Mat3::Zero();
  l(0, 1) = kShearRate_1_s;  // v_x = gamma y
  return l;
}

}  // namespace

CaseResult run_covariance_shear(const CaseOptions& options) {
  CaseResult r;
  r.name = "covariance_shear";
  const Mat3 l = shear_gradient();

  // Analytic gradient: L^2 = 0 makes (I - dt L)^-1 = I + dt L, exp(dt L) = I + dt L and
  // (I - dt L/2)^-1 (I + dt L/2) = I + dt L exactly, so N steps give F = I + N dt L = exp(L N dt).
  for (CovarianceIntegrator integrator : {CovarianceIntegrator::implicit_euler,
                                          CovarianceIntegrator::exponential,
                                          CovarianceIntegrator::cayley})
    for (double dt : {0.01, 0.25}) {
      KinematicLattice lattice = make_kinematic_lattice(4, kSupportInSpacings, l, 1);
      CovarianceSettings settings;
      settings.integrator = integrator;
      run_analytic_updates(lattice.particles, l, kSteps, dt, settings);
      const double error = max_relative_error(lattice.particles.covariance_m2, lattice.initial,
                                              exact_deformation(l, kSteps * dt), {});
      r.at_most(std::string(name_of(gaussian::kCovarianceIntegratorNames, integrator)) + ".analytic_L.dt" +
                    (dt == 0.01 ? "0.01" : "0.25") + ".max_rel_frobenius_error",
                error, 1e-12,
                "nilpotent L, every step exact (docs/validation.md#covariance_shear); "
                "1e-12 = round-off of 100 steps");
    }

  const double dt = 0.01;
  const Mat3 f = exact_deformation(l, kSteps * dt);

  // Corrected SPH gradient: exact for a linear field wherever G_i is invertible.
  {
    KinematicLattice lattice = make_kinematic_lattice(kLatticePerAxis, kSupportInSpacings, l, 2);
    CovarianceSettings settings;
    settings.gradient.form = VelocityGradientForm::corrected;
    const auto report = run_sph_updates(lattice, kSteps, dt, settings, sph::KernelType::cubic_spline);
    r.at_most("implicit_euler.corrected_sph_L.interior.max_rel_frobenius_error",
              max_relative_error(lattice.particles.covariance_m2, lattice.initial, f, lattice.interior),
              1e-10,
              "L G^-1 is exact for linear fields (docs/validation.md#covariance_shear); "
              "1e-10 for round-off of the sums");
    r.report("corrected_sph_L.fallbacks_per_step (of " +
                 std::to_string(lattice.particles.size()) + ")",
             static_cast<double>(report.correction_fallbacks),
             "particles whose G_i has an eigenvalue below min_correction_eigenvalue = 0.1");
  }

  // Plain SPH gradient (the paper's formula): on the lattice L_plain = L G with G = g I, the
  // lattice moment of kernel_moments (g = 1.020042 for the cubic spline at h = 2 dx).
  {
    KinematicLattice lattice = make_kinematic_lattice(kLatticePerAxis, kSupportInSpacings, l, 3);
    const sph::Kernel kernel(sph::KernelType::cubic_spline, lattice.support_radius_m);
    const gaussian::VelocityGradients plain = gaussian::compute_velocity_gradients(
        lattice.particles, lattice.neighbors.fluid, kernel, {});
    const double g = lattice_moments(sph::KernelType::cubic_spline, kSupportInSpacings, 0, 1).gradient_diagonal;
    double bias_min = 1e300, bias_max = -1e300, off_pattern = 0;
    for (Index i : lattice.interior) {
      const Mat3& li = plain.gradient_1_s[i];
      const double bias = li(0, 1) / kShearRate_1_s;
      bias_min = std::min(bias_min, bias);
      bias_max = std::max(bias_max, bias);
      off_pattern = std::max(off_pattern, (li - g * l).norm() / kShearRate_1_s);
    }
    r.near("plain_sph_L.interior.bias_ratio_Lxy_over_gamma", bias_max, g, 1e-12,
           "= lattice moment g of kernel_moments (same lattice sum); 1e-12 for round-off");
    r.at_most_round_off("plain_sph_L.interior.bias_ratio_spread", bias_max - bias_min, 1e-12,
              "uniform lattice: the same sum at every interior particle, round-off only");
    r.near("plain_sph_L.interior.bias_ratio_vs_issue", bias_max, 1.020042, 1e-6,
           "the plain gradient is 2 % too large (cubic spline, h = 2 dx), 1.020042 to 7 digits "
           "(docs/validation.md#kernel_moments)");
    r.at_most_round_off("plain_sph_L.interior.max_rel_deviation_from_gL", off_pattern, 1e-12,
              "L_plain = L G with G = g I on the lattice (velocity_gradient.h); round-off");
    CovarianceSettings settings;  // plain, implicit Euler: the paper's update
    run_sph_updates(lattice, kSteps, dt, settings, sph::KernelType::cubic_spline);
    r.at_most_round_off("implicit_euler.plain_sph_L.interior.max_rel_error_vs_biased_exact",
              max_relative_error(lattice.particles.covariance_m2, lattice.initial,
                                 exact_deformation(g * l, kSteps * dt), lattice.interior),
              1e-10, "g L is nilpotent too: implicit Euler reproduces exp(g L N dt); round-off");
    r.report("implicit_euler.plain_sph_L.interior.max_rel_error_vs_true_exact",
             max_relative_error(lattice.particles.covariance_m2, lattice.initial, f, lattice.interior),
             "the paper's formula on a lattice: Sigma off by the 2 % gradient bias");
  }
  if (!options.report_dir.empty()) write_metrics_csv(r, options.report_dir + "/covariance_shear.csv");
  return r;
}

}  // namespace gsph::validation
