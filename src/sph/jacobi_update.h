// How a DFSPH solve turns each particle's error into a stiffness increment (both solves share it).
#pragma once
#include <algorithm>

#include "core/settings_fields.h"

namespace gsph::sph {

enum class JacobiUpdate {
  // BK17 Algorithms 2 and 3 as the reference implementation ran them until late 2022 (release 2.16
  // uses `projected` at omega = 0.5): only compression raises a particle's stiffness (increment =
  // omega * max(e_i, 0) * factor_i), nothing lowers it within a step; the warm start is a fraction
  // of last step's sum, on compressed particles only.
  compression_only,
  // Projected Jacobi on the accumulated stiffness: total_i <- max(total_i + omega * e_i * factor_i, 0),
  // so expansion lowers a positive stiffness (a complementarity solve, see density_solve.cpp).
  projected,
};

// The error a particle's stiffness increment is computed from (signed error or rate e_i).
inline double increment_source(JacobiUpdate update, double e_i) {
  return update == JacobiUpdate::compression_only ? std::max(e_i, 0.0) : e_i;
}

// Which particles a compression-only solve warm-starts with last step's stiffness (the projected
// update warm-starts every particle: it can lower what it does not need).
enum class WarmStartParticles {
  // Every particle: a warm start then never depends on the sign of this step's error.
  all,
  // Only particles whose error before the warm start is positive (the reference implementation's
  // rule, SPlisHSPlasH's warmstartPressureSolve).
  compressed,
};

// Whether last step's stiffness is reused as the warm start of a particle with error e_i.
inline bool warm_starts(JacobiUpdate update, WarmStartParticles particles, double e_i) {
  return update != JacobiUpdate::compression_only || particles == WarmStartParticles::all || e_i > 0;
}

// The iteration keys both solves share (their tolerances differ in meaning and key: an error in
// the density solve, a rate times dt in the divergence solve). The solves derive from it, so
// their keys stay flat in the case file ("solver.density.max_iterations").
struct JacobiSolveSettings {
  int min_iterations = 2;    // SPlisHSPlasH default (BK17 Algorithm 3: "l < 2"); 1 in the
                             // divergence solve (divergence_solve.h)
  int max_iterations = 100;  // SPlisHSPlasH default
  double warm_start_factor = 0.5;  // of last step's stiffness sum (BK17 Sec. 4.3 and the reference
                                   // implementation's 0.5); 0 = off
  double relaxation = 1.0;  // Jacobi weight omega on each iteration's stiffness (density_solve.h)
  JacobiUpdate update = JacobiUpdate::compression_only;
};

template <class V>
void visit_fields(V& v, JacobiSolveSettings& s) {
  v.integer("min_iterations", s.min_iterations, Range::closed(0, 1e6), "iterations");
  v.integer("max_iterations", s.max_iterations, Range::closed(1, 1e6), "iterations");
  v.number("warm_start_factor", s.warm_start_factor, Range::closed(0, 1), "of last step's sum");
  v.number("relaxation", s.relaxation, Range::open_closed(0, 1), "Jacobi weight omega");
  v.choice("update", s.update,
           {{"compression_only", JacobiUpdate::compression_only}, {"projected", JacobiUpdate::projected}},
           "stiffness update rule (sph/jacobi_update.h)");
}

}  // namespace gsph::sph
