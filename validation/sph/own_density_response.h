// The DFSPH factor's defining identity, shared by the factor tests: a unit stiffness at particle i
// alone changes i's density rate by -dt / factor_i (density_and_factor.h; exact, the rate is
// linear in v). Returns (rate change) * factor_i / -dt, which is 1 up to round-off.
#pragma once
#include <vector>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"
#include "sph/pressure_update.h"

namespace gsph::sph {

inline double own_density_response_times_factor(const ParticleSet& fluid, const StepPairs& pairs,
                                                const std::vector<double>& factor, std::size_t i,
                                                double dt) {
  std::vector<double> rate0(fluid.size()), rate1(fluid.size()), q(fluid.size(), 0.0);
  compute_density_rate(fluid, pairs, rate0);
  ParticleSet moved = fluid;
  q[i] = 1.0;
  apply_stiffness_to_velocities(moved, pairs, q, dt);
  compute_density_rate(moved, pairs, rate1);
  return (rate1[i] - rate0[i]) * factor[i] / -dt;
}

}  // namespace gsph::sph
