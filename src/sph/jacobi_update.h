// How a DFSPH solve turns each particle's error into a stiffness increment (both solves share it).
#pragma once
#include <algorithm>

namespace gsph::sph {

enum class JacobiUpdate {
  // BK17 Algorithms 2 and 3 as the reference implementation runs them: only compression raises a
  // particle's stiffness (increment = omega * max(e_i, 0) * factor_i), nothing lowers it within a
  // step; the warm start is a fraction of last step's sum, on compressed particles only.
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

}  // namespace gsph::sph
