// Constant-density solve of DFSPH: corrects the predicted velocities until the predicted density
// error is within tolerance (Bender & Koschier 2017, Algorithm 3; stiffness Eq. 9).
#pragma once
#include <span>

#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "sph/divergence_solve.h"
#include "sph/jacobi_update.h"
#include "sph/pair_kernels.h"
#include "sph/solve_report.h"

namespace gsph::sph {

// Relaxation omega and the update rule: why omega = 1 with the compression-only update
// (docs/findings/jacobi_relaxation.md).
struct DensitySolveSettings : JacobiSolveSettings {
  double max_density_error_percent = 0.01;  // average, of rho0: SPlisHSPlasH's default and the
                                            // paper's "termination < 1e-2" (percent)
  // Which particles the warm start applies to: the reference rule (docs/findings/jacobi_relaxation.md).
  WarmStartParticles warm_start_particles = WarmStartParticles::compressed;
};

template <class V>
void visit_fields(V& v, DensitySolveSettings& s) {
  v.number("max_density_error_percent", s.max_density_error_percent, Range::open_closed(0, 100),
           "% of rho0, average over particles");
  visit_fields(v, static_cast<JacobiSolveSettings&>(s));
  v.choice("warm_start_particles", s.warm_start_particles,
           {{"all", WarmStartParticles::all}, {"compressed", WarmStartParticles::compressed}},
           "which particles the warm start applies to (sph/jacobi_update.h)");
}

// Reads x, v (the predicted v*), m, rho, factor and particles.kappa_density (last step's stiffness
// sum q = p / rho^2); writes v and kappa_density >= 0. Only compression counts (rho* < rho0 at a
// free surface is no error). The pressure of the step is rho^2 (kappa_density + kappa_divergence):
// both solves apply the same pairwise form with the same dt (see pressure_of_step).
SolveReport solve_density(ParticleSet& particles, const StepPairs& pairs,
                          std::span<const double> factor, double dt_s, double rest_density_kg_m3,
                          const DensitySolveSettings& settings, SolveScratch& scratch);

// p_i = rho_i^2 (kappa_density_i + kappa_divergence_i): the pressure whose pairwise force both solves
// applied in this step (in a resting fluid the divergence solve carries part of the weight).
void pressure_of_step(ParticleSet& particles);

}  // namespace gsph::sph
