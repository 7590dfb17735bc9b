// The fluid validation cases of docs/validation.md (free fall, momentum, solver convergence at
// the impact, the solves' stopping rule, the Martin & Moyce dam break, the hydrostatic column) and the viscous shear wave: each
// runs its case and judges every check against the limit table in src/validation/<case>.cpp,
// where each limit states its source.
#include <gtest/gtest.h>

#include "validation/convergence.h"
#include "validation/dam_break.h"
#include "validation/cases/expect_case.h"
#include "validation/free_fall.h"
#include "validation/hydrostatic.h"
#include "validation/momentum.h"
#include "validation/stopping_rule.h"
#include "validation/viscous_shear_wave.h"

namespace gsph::validation {
namespace {

TEST(FluidCases, FreeFall) { expect_all_metrics_pass(run_free_fall({build_report_dir()})); }
TEST(FluidCases, Momentum) { expect_all_metrics_pass(run_momentum({build_report_dir()})); }
TEST(FluidCases, ConvergenceAtImpact) { expect_all_metrics_pass(run_convergence({build_report_dir()})); }
TEST(FluidCases, StoppingRule) { expect_all_metrics_pass(run_stopping_rule({build_report_dir()})); }
TEST(FluidCases, DamBreakMartinMoyce) { expect_all_metrics_pass(run_dam_break({build_report_dir()})); }
// The configuration users run by default (cases/default.json) on the same experiment.
TEST(FluidCases, DamBreakDefaultConfiguration) {
  expect_all_metrics_pass(run_dam_break_default_configuration({build_report_dir()}));
}
TEST(FluidCases, ViscousShearWave) {
  expect_all_metrics_pass(run_viscous_shear_wave({build_report_dir()}));
}
TEST(FluidCases, Hydrostatic) { expect_all_metrics_pass(run_hydrostatic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
