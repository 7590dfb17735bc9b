// The direct divergence-free solve, used with solver.pressure = "direct": the DFSPH divergence
// system (BK17 Algorithm 2) solved exactly with SuiteSparse. A velocity change dt G q changes the
// density rate by dt (D G q) = dt A q (density_system.h), so with e = dt s (the density change
// the rate s makes over the step) the constraint reads e + dt^2 A q <= 0 with q >= 0 and
// complementarity: the density solve's problem with another right-hand side
// (complementarity.h). As in the iterative solve, a negative rate (expansion) needs no pressure
// and particles with fewer than min_neighbors neighbours get no constraint.
#pragma once
#include "reference/direct_density_solve.h"
#include "sph/divergence_solve.h"

namespace gsph::reference {

// Reads x, v, m; writes v, kappa_divergence = q >= 0 (the units of solve_divergence). The
// report's iterations are active-set iterations; its errors are the average compressive rate times
// dt in % of rho0, as in solve_divergence; converged = the set became stable.
sph::SolveReport solve_divergence_direct(ParticleSet& particles, const sph::StepPairs& pairs,
                                         double dt_s, double rest_density_kg_m3, int min_neighbors,
                                         const DirectDensitySolveSettings& settings);

}  // namespace gsph::reference
