// The fluid validation case that does not pass yet (issue 3 is open for it): the hydrostatic
// column settles over about 5 s but not fully (pressure L2 error 1.8-2.1 % against 2 %, end speed
// 2.3e-3 m/s against 1.4e-3 at 6 s). Its limits stay as stated in validation/cases/hydrostatic.cpp;
// ctest runs it with `ctest -L known_failure`, scripts/test.sh leaves it out until it is fixed.
#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/cases/hydrostatic.h"

namespace gsph::validation {
namespace {

TEST(FluidCases, Hydrostatic) { expect_all_metrics_pass(run_hydrostatic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
