// The fidelity_sphere validation case (docs/validation.md#fidelity_sphere): a ball of lattice
// particles at rest seen by an oblique camera, off the image centre. Its SPH surface and its
// rendered coverage lie between discs known in closed form (bounds derived from the lattice, the
// kernel's support and the rasteriser's rules), a ball of Gaussians below the rasteriser's alpha
// cut-off covers nothing, and the fidelity figures are those of the two masks.
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_fidelity_sphere(const CaseOptions& options);

}  // namespace gsph::validation
