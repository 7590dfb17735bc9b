#include "sph/state_errors.h"

#include <algorithm>
#include <vector>

#include "sph/pressure_update.h"

namespace gsph::sph {

StateErrors measure_state_errors(const ParticleSet& particles, const StepPairs& pairs, double dt_s,
                                 double rest_density_kg_m3) {
  StateErrors e;
  const std::size_t n = particles.size();
  if (n == 0) return e;
  std::vector<double> compression(n), divergence(n);
  double worst = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double excess = (particles.density_kg_m3[i] - rest_density_kg_m3) / rest_density_kg_m3;
    compression[i] = std::max(excess, 0.0);
    worst = std::max(worst, excess);
  }
  for_each_density_rate(particles, pairs, [&](std::size_t i, double rate) {
    divergence[i] = std::max(rate, 0.0) * dt_s / rest_density_kg_m3;
  });
  e.mean_compression_percent = 100.0 * average_in_order(compression);
  e.max_compression_percent = 100.0 * worst;
  e.mean_divergence_percent = 100.0 * average_in_order(divergence);
  return e;
}

}  // namespace gsph::sph
