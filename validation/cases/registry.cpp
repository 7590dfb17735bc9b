#include "validation/cases/case_result.h"
#include "validation/cases/kernel_moments.h"

namespace gsph::validation {

const std::vector<CaseEntry>& all_cases() {
  static const std::vector<CaseEntry> cases = {
      {"kernel_moments", "continuum and lattice moments of the SPH kernels", run_kernel_moments},
  };
  return cases;
}

}  // namespace gsph::validation
