// Validation case `implicit_pressure` (docs/validation.md#implicit_pressure): the DFSPH
// constant-density solve against the assembled system solved directly with SuiteSparse. Operator
// identities on jittered particles (matrix-free A vs assembled A, factor vs -1/A_ii), and on a
// settled hydrostatic tank and a dam-break frame the iterative pressure at decreasing tolerances
// against the direct solution with the same active set.
#pragma once
#include "sim/case_settings.h"
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_implicit_pressure(const CaseOptions& options);

// The scenes of the case, shared with the tests.
namespace implicit_pressure_scenes {
// 343 particles, r = 5 mm; wall_pressure: the Akinci wall term (boundary_akinci2012.h).
sim::CaseSettings jittered_block(bool with_boundary_particles,
                                 sph::BoundaryPressure wall_pressure = sph::BoundaryPressure::own);
sim::CaseSettings hydrostatic_tank();                            // 1024 particles, settles 0.6 s
sim::CaseSettings dam_break();                                   // 1000 particles, frame 0.15 s
}  // namespace implicit_pressure_scenes

}  // namespace gsph::validation
