// The refinement study (docs/validation.md#refinement): cases run by scripts/refinement.sh and by
// name, not by a plain `gsph validate` (minutes each).
#pragma once
#include "validation/case_result.h"

namespace gsph::validation {

CaseResult run_refinement_viscous(const CaseOptions& options);
CaseResult run_refinement_hydrostatic(const CaseOptions& options);
CaseResult run_refinement_dam_break(const CaseOptions& options);
CaseResult run_refinement_covariance(const CaseOptions& options);

}  // namespace gsph::validation
