// Runs the kinematic covariance validation cases (shear, rotation, stretch, models; docs/validation.md) and
// fails for every metric over its limit; the limits and their sources are in
// src/validation/covariance_*.cpp.
#include <gtest/gtest.h>

#include "validation/covariance_models.h"
#include "validation/covariance_rotation.h"
#include "validation/covariance_shear.h"
#include "validation/covariance_stretch.h"
#include "validation/cases/expect_case.h"

namespace gsph::validation {
namespace {

TEST(CovarianceShear, AllMetricsPass) { expect_all_metrics_pass(run_covariance_shear({build_report_dir()})); }
TEST(CovarianceRotation, AllMetricsPass) {
  expect_all_metrics_pass(run_covariance_rotation({build_report_dir()}));
}
TEST(CovarianceModels, AllMetricsPass) {
  expect_all_metrics_pass(run_covariance_models({build_report_dir()}));
}
TEST(CovarianceStretch, AllMetricsPass) {
  expect_all_metrics_pass(run_covariance_stretch({build_report_dir()}));
}

}  // namespace
}  // namespace gsph::validation
