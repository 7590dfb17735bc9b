#include "validation/ensemble.h"

#include <atomic>
#include <cmath>
#include <random>

#include "sim/initial_state.h"

namespace gsph::validation {

namespace {
std::atomic<unsigned> current_member{0};
}  // namespace

unsigned ensemble_member() { return current_member.load(); }
void set_ensemble_member(unsigned member) { current_member.store(member); }

void perturb_for_ensemble(std::vector<Vec3>& positions_m, double spacing_m, unsigned member) {
  if (member == 0) return;
  std::mt19937 rng(member);
  const double amplitude = 1e-9 * spacing_m;
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Vec3& x : positions_m) x += Vec3(u(rng), u(rng), u(rng));
}

double noise_band_from_members(const std::vector<double>& values) {
  double mean = 0;
  int n = 0;
  for (double x : values)
    if (std::isfinite(x)) mean += x, ++n;
  if (n < 2) return std::nan("");
  mean /= n;
  double sum2 = 0;
  for (double x : values)
    if (std::isfinite(x)) sum2 += (x - mean) * (x - mean);
  return 3 * std::sqrt(sum2 / (n - 1));
}

ParticleSet ensemble_start(const sim::CaseSettings& settings) {
  ParticleSet fluid = sim::make_fluid_blocks(settings);
  perturb_for_ensemble(fluid.position_m, 2 * settings.fluid.particle_radius_m, ensemble_member());
  return fluid;
}

}  // namespace gsph::validation
