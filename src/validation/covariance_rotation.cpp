#include "validation/covariance_rotation.h"

#include <cmath>
#include <numbers>

#include "validation/covariance_lattice.h"

namespace gsph::validation {

namespace {

using gaussian::CovarianceIntegrator;
using gaussian::CovarianceSettings;

constexpr double kOmega_rad_s = 1.0;

Mat3 rotation_gradient() {
  Mat3 l = Mat3::Zero();  // v = omega e_z x x: v_x = -omega y, v_y = omega x
  l(0, 1) = -kOmega_rad_s;
  l(1, 0) = kOmega_rad_s;
  return l;
}

// Sigma0 with in-plane axes along x (variance 4) and y (1), and z (0.25), in units of 1e-4 m^2.
Mat3 initial_covariance() { return Vec3(4e-4, 1e-4, 0.25e-4).asDiagonal(); }

Mat3 run(CovarianceIntegrator integrator, double dt, int steps) {
  ParticleSet p;
  p.resize(1);
  p.covariance_m2[0] = initial_covariance();
  CovarianceSettings settings;
  settings.integrator = integrator;
  run_analytic_updates(p, rotation_gradient(), steps, dt, settings);
  return p.covariance_m2[0];
}

}  // namespace

double error_vs_exact_rotation(gaussian::CovarianceIntegrator integrator, double dt, int steps) {
  const Mat3 sigma = run(integrator, dt, steps);
  return max_relative_error({sigma}, {initial_covariance()},
                            exact_deformation(rotation_gradient(), steps * dt), {});
}

CaseResult run_covariance_rotation(const CaseOptions& options) {
  CaseResult r;
  r.name = "covariance_rotation";
  // Closed form of implicit Euler: in the plane (I - theta J)^-1 = (I + theta J) / (1 + theta^2)
  // (J^2 = -I), a rotation by arctan(theta) scaled by (1 + theta^2)^(-1/2); z is untouched.
  const double dt = 0.01;
  const int steps = 1000;  // N <= 1000: round-off below 1e-12 (docs/validation.md#covariance_rotation)
  const double theta = kOmega_rad_s * dt;
  const Mat3 sigma = run(CovarianceIntegrator::implicit_euler, dt, steps);
  const double shrink = std::pow(1.0 + theta * theta, -steps);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> plane(sigma.topLeftCorner<2, 2>());
  const char* closed =
      "implicit Euler closed form (docs/validation.md#covariance_rotation); 1e-12 relative "
      "(N = 1000 steps of round-off)";
  r.at_most_round_off("implicit_euler.major_in_plane_eigenvalue_rel_error",
            std::abs(plane.eigenvalues()[1] / (4e-4 * shrink) - 1), 1e-12, closed);
  r.at_most_round_off("implicit_euler.minor_in_plane_eigenvalue_rel_error",
            std::abs(plane.eigenvalues()[0] / (1e-4 * shrink) - 1), 1e-12, closed);
  r.at_most_round_off("implicit_euler.det_rel_error",
            std::abs(sigma.determinant() / (initial_covariance().determinant() * shrink * shrink) - 1),
            1e-12, closed);
  r.at_most_round_off("implicit_euler.z_variance_rel_error", std::abs(sigma(2, 2) / 0.25e-4 - 1), 1e-12,
            "z is outside the rotation plane: unchanged; round-off");
  const Eigen::Vector2d major = plane.eigenvectors().col(1);
  const double predicted_angle = steps * std::atan(theta);
  // The axis is defined up to sign: compare angles modulo pi.
  const double angle_error = std::remainder(std::atan2(major.y(), major.x()) - predicted_angle,
                                            std::numbers::pi);
  r.at_most_round_off("implicit_euler.rotation_angle_rel_error", std::abs(angle_error) / predicted_angle,
            1e-12, closed);

  // Orders of convergence at T = 1 s for dt = 0.02 ... 0.0025 (N = 50 ... 400).
  const double t_end = 1.0;
  for (CovarianceIntegrator integrator : {CovarianceIntegrator::implicit_euler, CovarianceIntegrator::cayley}) {
    const bool euler = integrator == CovarianceIntegrator::implicit_euler;
    double previous = 0;
    for (int level = 0; level < 4; ++level) {
      const int n = 50 << level;
      const double error = error_vs_exact_rotation(integrator, t_end / n, n);
      const std::string name = std::string(euler ? "implicit_euler" : "cayley");
      r.report(name + ".error_vs_exact.N" + std::to_string(n), error,
               "relative Frobenius error of Sigma at T = 1 s");
      if (level > 0) {
        const std::string ratio_name = name + ".error_ratio.N" + std::to_string(n / 2) + "_to_N" +
                                       std::to_string(n);
        if (euler)
          r.near(ratio_name, previous / error, 2.0, 0.1,
                 "first order, ratio in [1.9, 2.1] (docs/validation.md#covariance_rotation)");
        else
          r.near(ratio_name, previous / error, 4.0, 0.2,
                 "second order, ratio in [3.8, 4.2] (docs/validation.md#covariance_rotation)");
      }
      previous = error;
    }
  }
  const Mat3 cayley = run(CovarianceIntegrator::cayley, dt, steps);
  r.at_most_round_off("cayley.det_rel_change", std::abs(cayley.determinant() / initial_covariance().determinant() - 1),
            1e-12,
            "Cayley of a skew L is orthogonal, det kept; round-off of N = 1000 steps "
            "(docs/validation.md#covariance_rotation)");
  r.at_most_round_off("exponential.error_vs_exact", error_vs_exact_rotation(CovarianceIntegrator::exponential, dt, steps),
            1e-12, "exp(dt L)^N = exp(L N dt) exactly; round-off of N = 1000 steps");
  if (!options.report_dir.empty()) write_metrics_csv(r, options.report_dir + "/covariance_rotation.csv");
  return r;
}

}  // namespace gsph::validation
