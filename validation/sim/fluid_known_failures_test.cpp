// The fluid validation case that does not pass yet (issue 3 is open for it): the hydrostatic
// column never settles (pressure L2 error 2.4-3.2 % against 2 %, end speed 0.02-0.07 m/s against
// 1.4e-3). Its limits stay as stated in validation/cases/hydrostatic.cpp; ctest runs it with
// `ctest -L known_failure`, scripts/test.sh leaves it out until it is fixed.
#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/cases/hydrostatic.h"

namespace gsph::validation {
namespace {

TEST(FluidCases, Hydrostatic) { expect_all_metrics_pass(run_hydrostatic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
