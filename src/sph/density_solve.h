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

// Relaxation: each DFSPH iteration is a Jacobi step on the pressure system A q = e with the diagonal
// 1/factor_i. Jacobi converges only if omega * lambda_max(D^-1 A) < 2. A Fourier analysis of the
// fluid lattice (spacing 2r, h = 4r, cubic spline; the symbol of A is |sum_j sin(k.x_j) m gradW_j|^2)
// gives lambda_max / D = 2.8 at k = 0.31 pi / spacing (3.2 at h = 2.15 spacings, 4.4 at 2.5), so
// omega = 1 (BK17) amplifies that mode by 1.8 per iteration: harmless for the 2-5 iterations of
// a typical step, an explosion when a hard step takes 100. omega = 0.5 (the weight IISPH uses,
// Ihmsen et al. 2014) bounds every mode's factor by max(|1 - 0.5 * 2.8|, ...) = 0.41 at h = 4r.
// That holds for the linear (projected) update. The compression-only update (the default, as the
// reference implementation) is stable at omega = 1: an oscillating mode raises only the particles
// it compresses, so its increments never change sign. Measured on the hydrostatic column
// (cases/hydrostatic.json, 1.5 s): projected omega = 0.5 leaves it sloshing (rms speed 0.031 m/s
// at the end, mean density swinging by 0.9 %), projected omega = 0.7 and 1 explode in the first
// steps, compression-only omega = 1 with a 0.5 warm start ends at rms 0.0055 m/s.
struct DensitySolveSettings : JacobiSolveSettings {
  double max_density_error_percent = 0.01;  // average, of rho0: SPlisHSPlasH's default and the
                                            // paper's "termination < 1e-2" (percent)
  // The reference implementation warm-starts only particles compressed before the warm start. On
  // a resting column that error is last step's residual, positive on about half of the particles,
  // so half start at 0.5 of their pressure and their neighbours at 0; the compression-only update
  // cannot take back what that over-pushes. The hydrostatic column, its velocities set to zero at
  // 1.5 s, moves at 0.034 m/s after one step of 1e-3 s with that rule and at 1.2e-3 m/s with every
  // particle warm-started (validation/sim/resting_column_test.cpp; 0.026 and 1.9e-3 m/s with the
  // published wall volumes and term); from 1 s to 6 s its largest speed stayed at 0.02-0.08 m/s
  // with that rule and fell to 2.3e-3 m/s at 6 s with `all` (published walls).
  // The reference rule stays the default: in the splashing default case (cases/default.json, box
  // boundary) `all` warm-starts particles flying apart and the run blows up at step 320
  // (117 m/s, against 8 m/s with the reference rule).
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
