// Density error and divergence of the state a step leaves (positions after advection and boundary
// handling, final velocities), measured on that state instead of taken from a solve's prediction.
#pragma once
#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {

struct StateErrors {
  double mean_compression_percent = 0;  // mean over all particles of max(rho_i - rho0, 0) / rho0
  double max_compression_percent = 0;   // max over all particles of (rho_i - rho0) / rho0
  double mean_divergence_percent = 0;   // mean of max(Drho_i/Dt, 0) dt / rho0, every particle counted
};

// Reads the summation densities of the current positions (particles.density_kg_m3, computed with
// `pairs`) and the velocities; the same averages as the solves' errors (BK17 Sec. 4), but with no
// particle left out and no prediction: rho_i itself, not rho_i + dt Drho_i/Dt.
StateErrors measure_state_errors(const ParticleSet& particles, const StepPairs& pairs, double dt_s,
                                 double rest_density_kg_m3);

}  // namespace gsph::sph
