// The fluid validation cases that do not pass yet (issue 3 is open for them): the hydrostatic
// column never settles (pressure L2 error ~12 % against 2 %, end speed ~0.08 m/s against 1.4e-3),
// and the Martin & Moyce dam break's residual column height misses its limit (RMS 0.063 against
// 0.05). Their limits stay as stated in validation/cases/; ctest runs them with
// `ctest -L known_failure`, scripts/test.sh leaves them out until they are fixed.
#include <gtest/gtest.h>

#include "validation/cases/dam_break.h"
#include "validation/cases/expect_case.h"
#include "validation/cases/hydrostatic.h"

namespace gsph::validation {
namespace {

TEST(FluidCases, Hydrostatic) { expect_all_metrics_pass(run_hydrostatic({build_report_dir()})); }
TEST(FluidCases, DamBreakMartinMoyce) { expect_all_metrics_pass(run_dam_break({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
