#include "reference/direct_divergence_solve.h"

#include <algorithm>

#include "sph/pressure_update.h"

namespace gsph::reference {

namespace {

// dt s_i with s the density rate, zero for particles with fewer than min_neighbors neighbours.
Vector rate_error(const ParticleSet& particles, const sph::StepPairs& pairs, double dt_s,
                  const std::vector<char>& eligible) {
  std::vector<double> rate(particles.size());
  sph::compute_density_rate(particles, pairs, rate);
  Vector e(static_cast<Eigen::Index>(particles.size()));
  for (std::size_t i = 0; i < particles.size(); ++i) e[i] = eligible[i] ? dt_s * rate[i] : 0.0;
  return e;
}

}  // namespace

sph::SolveReport solve_divergence_direct(ParticleSet& particles, const sph::StepPairs& pairs,
                                         double dt_s, double rest_density_kg_m3, int min_neighbors,
                                         const DirectDensitySolveSettings& settings) {
  const std::size_t n = particles.size();
  sph::SolveReport report;
  std::vector<char> eligible(n);
  for (std::size_t i = 0; i < n; ++i)
    eligible[i] = static_cast<int>(pairs.neighbors.fluid.count(static_cast<Index>(i)) +
                                   pairs.neighbors.boundary.count(static_cast<Index>(i))) >= min_neighbors;
  const DensitySystem system = assemble_system(particles, pairs);
  const Vector initial_error = rate_error(particles, pairs, dt_s, eligible);
  report.initial_error_percent = average_compression_percent(initial_error, rest_density_kg_m3);
  ComplementaritySettings loop;
  loop.max_iterations = settings.max_active_set_iterations;
  loop.activation_error_kg_m3 = settings.activation_error_percent / 100 * rest_density_kg_m3;
  // Start from the compressing particles and last step's set (the set changes little).
  std::vector<char> start(n);
  for (std::size_t i = 0; i < n; ++i)
    start[i] = particles.kappa_divergence[i] > 0 || initial_error[i] > loop.activation_error_kg_m3;
  const ComplementaritySolution solution = solve_complementarity(
      system, initial_error, dt_s, rest_density_kg_m3, start, loop, &eligible);
  report.iterations = solution.iterations;
  report.history_percent = solution.history_percent;
  const Vector& q = solution.q;
  std::copy(q.data(), q.data() + n, particles.kappa_divergence.begin());
  sph::apply_stiffness_to_velocities(particles, pairs, {q.data(), n}, dt_s);  // v += dt G q
  report.final_error_percent =
      average_compression_percent(rate_error(particles, pairs, dt_s, eligible), rest_density_kg_m3);
  report.converged = solution.stable;
  return report;
}

}  // namespace gsph::reference
