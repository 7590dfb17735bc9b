#include "reference/direct_density_solve.h"

#include <algorithm>

#include "sph/pressure_update.h"

namespace gsph::reference {

sph::SolveReport solve_density_direct(ParticleSet& particles, const sph::StepPairs& pairs,
                                      double dt_s, double rest_density_kg_m3,
                                      const DirectDensitySolveSettings& settings,
                                      DirectDensitySolveDetails* details) {
  const std::size_t n = particles.size();
  DirectDensitySolveDetails local;
  DirectDensitySolveDetails& out = details != nullptr ? *details : local;
  out = {};
  sph::SolveReport report;
  const DensitySystem system = assemble_system(particles, pairs);
  out.timings.assembly_s = system.assembly_s;
  const Vector initial_error = predicted_density_error(particles, pairs, dt_s, rest_density_kg_m3);
  report.initial_error_percent = average_compression_percent(initial_error, rest_density_kg_m3);
  const double threshold = settings.activation_error_percent / 100 * rest_density_kg_m3;
  // A particle without neighbours has A_ii = 0 (no pressure can act on it): never in the set.
  // Start from last step's set plus the compressed particles (the set changes little between
  // steps); without a last step from every particle, because starting from the compressed ones
  // only grows the set by one layer per factorisation above a compressed floor.
  const bool has_last_step =
      std::any_of(particles.kappa_density.begin(), particles.kappa_density.end(),
                  [](double q_i) { return q_i > 0; });
  std::vector<char> active(n);
  for (std::size_t i = 0; i < n; ++i)
    active[i] = !has_last_step || particles.kappa_density[i] > 0 || initial_error[i] > threshold;
  ComplementaritySettings loop;
  loop.max_iterations = settings.max_active_set_iterations;
  loop.activation_error_kg_m3 = threshold;
  const ComplementaritySolution solution =
      solve_complementarity(system, initial_error, dt_s, rest_density_kg_m3, active, loop);
  report.iterations = solution.iterations;
  report.history_percent = solution.history_percent;
  out.timings.assembly_s += solution.timings.assembly_s;
  out.timings.factorization_s += solution.timings.factorization_s;
  out.timings.solve_s += solution.timings.solve_s;
  out.relative_residual = solution.relative_residual;
  out.active_set_stable = solution.stable;
  const Vector& q = solution.q;
  std::copy(q.data(), q.data() + n, particles.kappa_density.begin());
  sph::apply_stiffness_to_velocities(particles, pairs, {q.data(), n}, dt_s);  // v += dt G q
  const Vector final_error = predicted_density_error(particles, pairs, dt_s, rest_density_kg_m3);
  for (std::size_t i = 0; i < n; ++i) {
    particles.pressure_pa[i] = q[i] * particles.density_kg_m3[i] * particles.density_kg_m3[i];
    out.active_particles += q[i] > 0;
  }
  report.final_error_percent = average_compression_percent(final_error, rest_density_kg_m3);
  report.converged = out.active_set_stable;
  return report;
}

}  // namespace gsph::reference
