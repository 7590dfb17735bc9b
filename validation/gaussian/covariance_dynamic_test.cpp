// Pins the covariance update inside the simulation: the "covariance" case section switches the
// post-step hook on and off, the hook is exactly update_covariances on the step's data, and the
// covariance_dynamic case (dam break, three integrators) keeps Sigma positive definite.
#include <gtest/gtest.h>

#include "gaussian/covariance_update.h"
#include "sim/simulation.h"
#include "validation/covariance_dynamic.h"
#include "validation/cases/expect_case.h"

namespace gsph::validation {
namespace {

sim::CaseSettings small_dam_break() {
  sim::CaseSettings s;
  s.fluid.particle_radius_m = 0.01;
  s.boundary.model = sim::BoundaryModel::aabb;
  s.boundary.box_min_m = Vec3::Zero();
  s.boundary.box_max_m = Vec3(0.3, 0.1, 0.3);
  sim::FluidBlockSettings block;
  block.max_m = Vec3(0.1, 0.1, 0.2);
  s.fluid_blocks = {block};
  return s;
}

TEST(CovarianceHook, CaseSectionSwitchesTheUpdate) {
  sim::CaseSettings off = small_dam_break();
  off.covariance.enabled = false;
  sim::Simulation still(off);
  const std::vector<Mat3> initial = still.fluid().covariance_m2;
  for (int k = 0; k < 5; ++k) still.step();
  EXPECT_EQ(still.fluid().covariance_m2, initial);

  // Enabled: the same as calling update_covariances after each step by hand (bitwise).
  sim::CaseSettings on = small_dam_break();
  on.covariance.integrator = gaussian::CovarianceIntegrator::cayley;
  sim::Simulation moving(on);
  sim::Simulation by_hand(off);
  by_hand.post_step_hooks.push_back([&](const sim::PostStepContext& c) {
    gaussian::update_covariances(c.fluid, c.neighbors, c.kernel, c.dt_s, on.covariance);
  });
  for (int k = 0; k < 5; ++k) {
    moving.step();
    by_hand.step();
  }
  EXPECT_EQ(moving.fluid().covariance_m2, by_hand.fluid().covariance_m2);
  EXPECT_NE(moving.fluid().covariance_m2, initial);  // the falling column deforms
}

TEST(CovarianceDynamic, AllMetricsPass) { expect_all_metrics_pass(run_covariance_dynamic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
