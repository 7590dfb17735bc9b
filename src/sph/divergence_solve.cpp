#include "sph/divergence_solve.h"

#include <algorithm>

#include "sph/pressure_update.h"

namespace gsph::sph {

namespace {

// The rate of density change (signed; zero for neighbour-deficient particles) into scratch.source,
// and the average of its compressive part as percent of rho0 per step.
double clamped_rate_error_percent(const ParticleSet& particles, const StepPairs& pairs,
                                  double dt_s, double rest_density_kg_m3, int min_neighbors,
                                  SolveScratch& scratch) {
  const NeighborList& fluid = pairs.neighbors.fluid;
  const NeighborList& boundary = pairs.neighbors.boundary;
  for_each_density_rate(particles, pairs, [&](std::size_t i, double s_i) {
    const Index count = fluid.count(static_cast<Index>(i)) + boundary.count(static_cast<Index>(i));
    const double rate = static_cast<int>(count) < min_neighbors ? 0.0 : s_i;
    scratch.source[i] = rate;
    scratch.error[i] = std::max(rate, 0.0) * dt_s / rest_density_kg_m3;
  });
  return 100.0 * average_in_order(scratch.error);
}

}  // namespace

// Units: with s_i the density rate, the per-iteration stiffness is q_i = s_i / dt * factor_i
// (BK17 Eq. 12 divided by rho_i), and v_i -= dt * sum_j m_j (q_i + q_j) gradW_ij removes s_i
// (derivation: the change of s_i is -dt q_i / factor_i for the own-particle term). q has the units
// of p/rho^2; kappa_divergence stores its sum over the step, so that a warm start with a different
// dt applies the same pressure-like quantity. As in the density solve (density_solve.cpp), the
// iteration is projected Jacobi on the accumulated stiffness (total_i >= 0).
SolveReport solve_divergence(ParticleSet& particles, const StepPairs& pairs,
                             std::span<const double> factor, double dt_s,
                             double rest_density_kg_m3, const DivergenceSolveSettings& settings,
                             SolveScratch& scratch) {
  SolveReport report;
  const std::size_t n = particles.size();
  if (!settings.enabled) {
    std::fill(particles.kappa_divergence.begin(), particles.kappa_divergence.end(), 0.0);
    return report;
  }
  scratch.source.resize(n);
  scratch.stiffness.resize(n);
  scratch.error.resize(n);
  const double omega = settings.relaxation;
  const double tolerance = settings.max_divergence_error_percent;
  double error = clamped_rate_error_percent(particles, pairs, dt_s, rest_density_kg_m3,
                                            settings.min_neighbors, scratch);
  std::vector<double>& total = particles.kappa_divergence;
  if (settings.warm_start_factor > 0) {
    // No warm start for neighbour-deficient particles: the solve does not act on them. The
    // reference implementation's rule (compressed particles only) stays here: unlike the density
    // solve's (density_solve.h), it left a settled hydrostatic column as it was (largest speed
    // 2.1-2.6e-3 m/s over 0.3 s, against 2.1-2.7e-3 m/s with no warm start in either solve).
    const NeighborList& fluid = pairs.neighbors.fluid;
    const NeighborList& boundary = pairs.neighbors.boundary;
    for (std::size_t i = 0; i < n; ++i) {
      const int count = static_cast<int>(fluid.count(static_cast<Index>(i)) +
                                         boundary.count(static_cast<Index>(i)));
      const bool warm =
          count >= settings.min_neighbors &&
          warm_starts(settings.update, WarmStartParticles::compressed, scratch.source[i]);
      total[i] = warm ? settings.warm_start_factor * std::max(total[i], 0.0) : 0.0;
    }
    apply_stiffness_to_velocities(particles, pairs, total, dt_s);
    error = clamped_rate_error_percent(particles, pairs, dt_s, rest_density_kg_m3,
                                       settings.min_neighbors, scratch);
  } else {
    std::fill(total.begin(), total.end(), 0.0);
  }
  report.initial_error_percent = error;
  while ((report.iterations < settings.min_iterations || error > tolerance) &&
         report.iterations < settings.max_iterations) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double s_i = increment_source(settings.update, scratch.source[i]);
      const double q_i = omega * s_i / dt_s * factor[i];  // BK17 Eq. 12 / rho_i
      const double projected = std::max(total[i] + q_i, 0.0);
      scratch.stiffness[i] = projected - total[i];
      total[i] = projected;
    }
    apply_stiffness_to_velocities(particles, pairs, scratch.stiffness, dt_s);
    error = clamped_rate_error_percent(particles, pairs, dt_s, rest_density_kg_m3,
                                       settings.min_neighbors, scratch);
    ++report.iterations;
    report.history_percent.push_back(error);
  }
  report.final_error_percent = error;
  report.converged = error <= tolerance;
  return report;
}

}  // namespace gsph::sph
