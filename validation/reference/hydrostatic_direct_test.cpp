// docs/validation.md#hydrostatic_direct_test: the hydrostatic case (cases/hydrostatic.json) passes
// with solver.pressure = "direct", the DFSPH density solve replaced by the SuiteSparse solve with
// an active-set loop. Limits are those of run_hydrostatic (src/validation/hydrostatic.cpp), with
// their sources. Label long (not in scripts/test.sh): 39 min on one thread with OpenBLAS. The end
// speed samples the creep of whichever packing the chaotic rearrangement ends in: 7.7e-4 m/s with
// OpenBLAS, 2.8e-3 m/s (over the limit) with the reference BLAS (README "Status");
// settled_column_direct_test is the comparison of the two solvers that chaos does not blur.
#include <gtest/gtest.h>

#include <iostream>

#include "validation/case_files.h"
#include "validation/cases/expect_case.h"
#include "validation/hydrostatic.h"

namespace gsph::validation {
namespace {

// The hydrostatic case's rows with the direct pressure solve (its rest speed reported, as in the
// case: one run samples the creep of one packing).
TEST(HydrostaticDirect, PassesWithDirectPressureSolve) {
  expect_all_metrics_pass(hydrostatic_result(
      "hydrostatic_direct", load_shipped_case("hydrostatic", {"solver.pressure=direct"}), {}, false));
}

}  // namespace
}  // namespace gsph::validation

