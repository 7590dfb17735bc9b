// Stops a run that has left the physically meaningful regime: a NaN or infinity in a position or
// velocity, a particle far outside the container, a pressure solve stuck at its iteration limit
// with an error far above tolerance for several steps, or a solve whose error ends above any fluid
// state (a diverging iteration: the box clamp would otherwise pile the particles silently into the
// container's faces and the run would go on at rest). It throws gsph::DivergenceError naming the
// step, the particle and the value (exit code 3); files written so far stay valid.
#pragma once
#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "sph/solve_report.h"

namespace gsph::sim {

struct GuardSettings {
  // A solve counts as stalled when it hits max_iterations with error > stall_factor * tolerance
  // (docs/design.md#exit-codes); the run stops after this many consecutive stalled steps.
  double stall_factor = 100;
  int max_stalled_steps = 5;
  // A solve whose final average error exceeds this many percent of rho0 stops the run at once:
  // 100 % means particles predicted at twice the rest density (or a density rate that doubles it
  // within a step), which no converging solve leaves.
  double max_final_error_percent = 100;
  // "Far outside": farther than this many container diagonals beyond the container (if any).
  double escape_distance_in_box_diagonals = 1.0;
};

template <class V>
void visit_fields(V& v, GuardSettings& s) {
  v.number("stall_factor", s.stall_factor, Range::open_closed(1, 1e12), "x tolerance");
  v.integer("max_stalled_steps", s.max_stalled_steps, Range::closed(1, 1e9), "steps");
  v.number("max_final_error_percent", s.max_final_error_percent, Range::positive(),
           "percent of rho0");
  v.number("escape_distance_in_box_diagonals", s.escape_distance_in_box_diagonals,
           Range::positive(), "container diagonals");
}

struct GuardState {
  int stalled_density_steps = 0;
  int stalled_divergence_steps = 0;
};

struct SolveLimits {
  int max_iterations = 0;
  double tolerance_percent = 0;
};

// What the guard compares against, all from the case: the container (if any) and both solves'
// iteration limits and tolerances.
struct GuardLimits {
  bool has_container = false;
  Vec3 box_min_m = Vec3::Zero();
  Vec3 box_max_m = Vec3::Zero();
  SolveLimits density;
  SolveLimits divergence;
};

struct CaseSettings;
// The container of every boundary model but "none", and the limits of solver.density / .divergence.
GuardLimits guard_limits(const CaseSettings& settings);

// Throws DivergenceError if the state is broken.
void check_divergence(GuardState& state, const GuardSettings& settings, const GuardLimits& limits,
                      long step, const ParticleSet& particles, const sph::SolveReport& density,
                      const sph::SolveReport& divergence);

}  // namespace gsph::sim
