// The fluid validation case that does not pass yet (issue 3 is open for it): the hydrostatic
// column passes its pressure, density, height and energy limits but still moves at 2.0e-3 m/s
// at 6 s against the 1.4e-3 m/s limit (the density tolerance's floor, README "Status"). Its limits stay as stated in validation/cases/hydrostatic.cpp;
// ctest runs it with `ctest -L known_failure`, scripts/test.sh leaves it out until it is fixed.
#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/cases/hydrostatic.h"

namespace gsph::validation {
namespace {

TEST(FluidCases, Hydrostatic) { expect_all_metrics_pass(run_hydrostatic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
