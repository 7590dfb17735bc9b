#include "sph/density_solve.h"

#include <algorithm>

#include "sph/pressure_update.h"

namespace gsph::sph {

namespace {

// Predicted density error rho*_i - rho0 (signed; rho*_i = rho_i + dt * rate_i, BK17 Eq. 8) into
// scratch.source, and the average of its compressive part as percent of rho0.
double predicted_error_percent(const ParticleSet& particles, const StepPairs& pairs, double dt_s,
                               double rest_density_kg_m3, SolveScratch& scratch) {
  for_each_density_rate(particles, pairs, [&](std::size_t i, double rate) {
    const double predicted = particles.density_kg_m3[i] + dt_s * rate;
    scratch.source[i] = predicted - rest_density_kg_m3;
    scratch.error[i] = std::max(scratch.source[i], 0.0) / rest_density_kg_m3;
  });
  return 100.0 * average_in_order(scratch.error);
}

}  // namespace

// With e_i = rho*_i - rho0 the stiffness is q_i = e_i / dt^2 * factor_i = kappa_i / rho_i of BK17
// Eq. 9, and v_i -= dt * sum_j m_j (q_i + q_j) gradW_ij (Eq. 10 over rho_i) removes e_i in the
// own-particle approximation. q has the units of p / rho^2, independent of dt.
// Pressures >= 0 with compression-only errors make this a complementarity problem. Both updates
// (sph/jacobi_update.h) keep total_i = max(total_i + omega q_i, 0). The projected update uses the
// signed e_i, so expansion lowers a positive pressure and the iteration converges to the
// complementarity solution (the direct solve's). The compression-only update uses max(e_i, 0):
// stable at omega = 1, but a pressure never drops within a step, so its warm start must be a
// fraction (0.5): with the full sum it ratchets up from step to step (measured on the hydrostatic
// case: the largest speed in the last 0.3 s of the run 0.14 m/s, against 0.04 m/s with 0.5).
SolveReport solve_density(ParticleSet& particles, const StepPairs& pairs,
                          std::span<const double> factor, double dt_s, double rest_density_kg_m3,
                          const DensitySolveSettings& settings, SolveScratch& scratch) {
  SolveReport report;
  const std::size_t n = particles.size();
  scratch.source.resize(n);
  scratch.stiffness.resize(n);
  scratch.error.resize(n);
  const double omega = settings.relaxation;
  const double tolerance = settings.max_density_error_percent;
  double error = predicted_error_percent(particles, pairs, dt_s, rest_density_kg_m3, scratch);
  std::vector<double>& total = particles.kappa_density;
  if (settings.warm_start_factor > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      const bool warm =
          warm_starts(settings.update, settings.warm_start_particles, scratch.source[i]);
      total[i] = warm ? settings.warm_start_factor * std::max(total[i], 0.0) : 0.0;
    }
    apply_stiffness_to_velocities(particles, pairs, total, dt_s);
    error = predicted_error_percent(particles, pairs, dt_s, rest_density_kg_m3, scratch);
  } else {
    std::fill(total.begin(), total.end(), 0.0);
  }
  report.initial_error_percent = error;
  const double inverse_dt2 = 1.0 / (dt_s * dt_s);
  while ((report.iterations < settings.min_iterations || error > tolerance) &&
         report.iterations < settings.max_iterations) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double e_i = increment_source(settings.update, scratch.source[i]);
      const double q_i = omega * e_i * inverse_dt2 * factor[i];  // BK17 Eq. 9 / rho_i
      const double projected = std::max(total[i] + q_i, 0.0);
      scratch.stiffness[i] = projected - total[i];
      total[i] = projected;
    }
    apply_stiffness_to_velocities(particles, pairs, scratch.stiffness, dt_s);
    error = predicted_error_percent(particles, pairs, dt_s, rest_density_kg_m3, scratch);
    ++report.iterations;
    report.history_percent.push_back(error);
  }
  report.final_error_percent = error;
  report.converged = error <= tolerance;
  return report;
}

void pressure_of_step(ParticleSet& particles) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = particles.density_kg_m3[i];
    particles.pressure_pa[i] = rho * rho * (particles.kappa_density[i] + particles.kappa_divergence[i]);
  }
}

}  // namespace gsph::sph
