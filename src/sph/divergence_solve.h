// Divergence-free solve of DFSPH: corrects velocities until the predicted rate of density change
// is within tolerance (Bender & Koschier 2017, Algorithm 2; factor from Eq. 11, stiffness Eq. 12).
#pragma once
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "sph/jacobi_update.h"
#include "sph/pair_kernels.h"
#include "sph/solve_report.h"

namespace gsph::sph {

struct DivergenceSolveSettings : JacobiSolveSettings {
  // SPlisHSPlasH's divergence loop runs at least once (the density solve's at least twice).
  DivergenceSolveSettings() : JacobiSolveSettings{.min_iterations = 1} {}

  bool enabled = true;
  double max_divergence_error_percent = 0.1;  // average, of rho0 per step: SPlisHSPlasH's default;
                                              // the paper's runs use 0.01 ("< 1e-2")
  // Particles with fewer neighbours (fluid + boundary) get no divergence source: near-isolated
  // particles at a splash have no meaningful divergence (SPlisHSPlasH uses 20 in 3D).
  int min_neighbors = 20;
};

template <class V>
void visit_fields(V& v, DivergenceSolveSettings& s) {
  v.boolean("enabled", s.enabled, "run the divergence-free solve");
  v.number("max_divergence_error_percent", s.max_divergence_error_percent,
           Range::open_closed(0, 100), "% of rho0 per time step, average");
  visit_fields(v, static_cast<JacobiSolveSettings&>(s));
  v.integer("min_neighbors", s.min_neighbors, Range::closed(0, 1000), "neighbours");
}

// Per-particle work arrays of a solve, kept between steps to avoid reallocation.
struct SolveScratch {
  std::vector<double> source;     // [n] density error (density solve) or rate (divergence solve)
  std::vector<double> stiffness;  // [n] this iteration's q_i
  std::vector<double> error;      // [n] the clamped per-particle error entering the average
};

// Reads x, v, m, factor and particles.kappa_divergence (last step's stiffness sum, units in
// divergence_solve.cpp); writes v and kappa_divergence. Only compression counts
// (a negative rate, i.e. expansion at a free surface, is clamped to zero). Not converging is
// reported, not thrown: the caller decides.
SolveReport solve_divergence(ParticleSet& particles, const StepPairs& pairs,
                             std::span<const double> factor, double dt_s,
                             double rest_density_kg_m3, const DivergenceSolveSettings& settings,
                             SolveScratch& scratch);

}  // namespace gsph::sph
