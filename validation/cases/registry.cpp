#include "validation/cases/case_result.h"
#include "validation/cases/covariance_dynamic.h"
#include "validation/cases/covariance_rotation.h"
#include "validation/cases/covariance_shear.h"
#include "validation/cases/covariance_stretch.h"
#include "validation/cases/filling_solid.h"
#include "validation/cases/implicit_pressure.h"
#include "validation/cases/kernel_moments.h"

namespace gsph::validation {

const std::vector<CaseEntry>& all_cases() {
  static const std::vector<CaseEntry> cases = {
      {"kernel_moments", "continuum and lattice moments of the SPH kernels", run_kernel_moments},
      {"implicit_pressure", "DFSPH density solve vs the assembled system solved by SuiteSparse",
       run_implicit_pressure},
      {"filling_solid", "internal filling of test shapes and the donut scene", run_filling_solid},
      {"covariance_shear", "Sigma under simple shear: exact integrators, SPH gradient bias",
       run_covariance_shear},
      {"covariance_rotation", "Sigma under rigid rotation: implicit Euler closed form, orders",
       run_covariance_rotation},
      {"covariance_stretch", "det Sigma under trace-free strain: second-order volume change",
       run_covariance_stretch},
      {"covariance_dynamic", "det Sigma / det Sigma0 after a small dam break, three integrators",
       run_covariance_dynamic},
  };
  return cases;
}

}  // namespace gsph::validation
