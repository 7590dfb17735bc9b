// Pins the SuiteSparse implicit-pressure reference (docs/validation.md#implicit_pressure): the
// implicit_pressure case (operator identities, DFSPH vs direct pressure on a hydrostatic tank and a
// dam-break frame) and the hydrostatic case run with solver.pressure = "direct".
#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/implicit_pressure.h"

namespace gsph::validation {
namespace {

TEST(ImplicitPressure, AllMetricsPass) { expect_all_metrics_pass(run_implicit_pressure({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
