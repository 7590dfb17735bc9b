#include "validation/covariance_stretch.h"

#include <cmath>

#include "validation/covariance_lattice.h"

namespace gsph::validation {

namespace {

using gaussian::CovarianceIntegrator;
using gaussian::CovarianceSettings;

// log(det Sigma_N / det Sigma_0) after N steps of dt with a constant gradient.
double log_det_ratio(const Mat3& l, CovarianceIntegrator integrator, double dt, int steps) {
  ParticleSet p;
  p.resize(1);
  const Mat3 initial = Vec3(4e-4, 1e-4, 0.25e-4).asDiagonal();
  p.covariance_m2[0] = initial;
  CovarianceSettings settings;
  settings.integrator = integrator;
  run_analytic_updates(p, l, steps, dt, settings);
  return std::log(p.covariance_m2[0].determinant() / initial.determinant());
}

double spectral_radius(const Mat3& l) {
  return Eigen::EigenSolver<Mat3>(l).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

// Derivation. With A = (I - dt L)^-1 and tr L = 0, per step
//   log det(A Sigma A^T) - log det Sigma = -2 log det(I - dt L) = -2 sum_k log(1 - dt lambda_k)
//     = 2 sum_{m>=1} dt^m tr(L^m) / m = dt^2 tr(L^2) + (2/3) dt^3 tr(L^3) + R_4,
// (series convergent for dt rho < 1, rho = spectral radius of L), |tr(L^m)| <= 3 rho^m, so
//   |R_4| <= 2 sum_{m>=4} 3 (dt rho)^m / m <= (3/2) (dt rho)^4 / (1 - dt rho),
//   |(2/3) dt^3 tr(L^3) + R_4| <= 2 (dt rho)^3 / (1 - dt rho).
// After N steps: log(det Sigma_N / det Sigma_0) = N dt^2 tr(L^2) + N (2/3) dt^3 tr(L^3) + N R_4;
// at fixed T = N dt the first-order prediction is off by at most 2 T rho^3 dt^2 / (1 - dt rho):
// agreement to O(dt^2).
CaseResult run_covariance_stretch(const CaseOptions& options) {
  CaseResult r;
  r.name = "covariance_stretch";
  struct Field {
    const char* name;
    Mat3 l;
  };
  Mat3 pure = Mat3::Zero();
  pure.diagonal() = Vec3(1.0, -1.0, 0.0);  // a = 1 1/s
  Mat3 general;
  general << 0.3, 0.8, -0.2,  //
      0.1, -0.5, 0.6,         //
      0.4, 0.2, 0.2;          // trace 0
  const double t_end = 0.5;
  for (const Field& field : {Field{"pure_strain", pure}, Field{"general_trace_free", general}}) {
    const Mat3& l = field.l;
    const double rho = spectral_radius(l);
    const double tr_l2 = (l * l).trace();
    const double tr_l3 = (l * l * l).trace();
    for (int n : {50, 100, 200}) {
      const double dt = t_end / n;
      const std::string key = std::string(field.name) + ".N" + std::to_string(n);
      const double measured = log_det_ratio(l, CovarianceIntegrator::implicit_euler, dt, n);
      const double predicted = n * dt * dt * tr_l2;
      const double x = dt * rho;
      r.report(key + ".implicit_euler.log_det_ratio", measured, "log(det Sigma_N / det Sigma_0)");
      r.report(key + ".first_order_prediction", predicted, "N dt dt tr(L^2)");
      r.at_most(key + ".implicit_euler.deviation_from_prediction", std::abs(measured - predicted),
                2 * n * x * x * x / (1 - x),
                "bound 2 N (dt rho)^3 / (1 - dt rho) = O(dt^2) at fixed T (covariance_stretch.cpp)");
      r.at_most(key + ".implicit_euler.deviation_from_third_order_term",
                std::abs(measured - predicted - n * (2.0 / 3.0) * dt * dt * dt * tr_l3),
                1.5 * n * x * x * x * x / (1 - x) + 1e-13,
                "bound (3/2) N (dt rho)^4 / (1 - dt rho) on the remainder after (2/3) N dt^3 tr(L^3); "
                "1e-13 for round-off of the log det");
      r.at_most_round_off(key + ".exponential.log_det_ratio",
                std::abs(log_det_ratio(l, CovarianceIntegrator::exponential, dt, n)), 1e-12,
                "det exp(dt L) = exp(dt tr L) = 1: volume kept; round-off");
      r.report(key + ".cayley.log_det_ratio", log_det_ratio(l, CovarianceIntegrator::cayley, dt, n),
               "odd terms only: (1/6) N dt^3 tr(L^3) + O(N dt^5)");
    }
  }
  if (!options.report_dir.empty()) write_metrics_csv(r, options.report_dir + "/covariance_stretch.csv");
  return r;
}

}  // namespace gsph::validation
