// The direct constant-density solve, selectable in a case as solver.pressure = "direct": the
// DFSPH density system (density_system.h) solved exactly with SuiteSparse, with an active-set loop
// for the constraint p >= 0 (solve; drop particles with q < 0; add clamped particles still
// compressed; repeat until the set is stable). Meant for small scenes, to compare frames with the
// iterative solve; it writes the same fields solve_density does.
#pragma once
#include "core/settings_fields.h"
#include "reference/complementarity.h"
#include "reference/direct_solve.h"
#include "sph/solve_report.h"

namespace gsph::reference {

struct DirectDensitySolveSettings {
  int max_active_set_iterations = 50;  // each one a factorisation; the hydrostatic and dam-break
                                       // scenes settle in a few (measured, implicit_pressure case)
  // A dropped particle re-enters the set when its predicted compression exceeds this, % of rho0:
  // far above the round-off of rho* (1e-16 rho0 per term over ~50 neighbours), far below any
  // solver tolerance (0.01 %), so the set does not flicker on round-off.
  double activation_error_percent = 1e-10;
};

template <class V>
void visit_fields(V& v, DirectDensitySolveSettings& s) {
  v.integer("max_active_set_iterations", s.max_active_set_iterations, Range::closed(1, 1e6),
            "factorisations per step");
  v.number("activation_error_percent", s.activation_error_percent, Range::closed(0, 100),
           "% of rho0");
}

struct DirectDensitySolveDetails {
  DirectSolveTimings timings;        // summed over the active-set iterations
  double relative_residual = 0;      // of the last solve
  std::size_t active_particles = 0;  // |S| at the end
  bool active_set_stable = false;
};

// Reads x, v (the predicted v*), m, rho and kappa_density (last step's q: its positive entries start
// the active set); writes v, kappa_density = q and pressure_pa = rho^2 q >= 0.
// The report's iterations are active-set iterations; its errors are the average compressive
// predicted density error in % of rho0, as in solve_density; converged = the set became stable.
sph::SolveReport solve_density_direct(ParticleSet& particles, const sph::StepPairs& pairs,
                                      double dt_s, double rest_density_kg_m3,
                                      const DirectDensitySolveSettings& settings,
                                      DirectDensitySolveDetails* details = nullptr);

}  // namespace gsph::reference
