// Pins the covariance update inside the simulation: the "covariance" case section switches the
// post-step hook on and off, the hook is exactly advance_covariances on the step's data, which
// matches update_covariances + limit_covariance_stretch (kernel evaluated again at the hook's
// positions) up to the single-precision pair gradients, and the covariance_dynamic case (dam break, three integrators) keeps Sigma positive definite.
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

  // Enabled: the same as calling advance_covariances after each step by hand (bitwise).
  sim::CaseSettings on = small_dam_break();
  on.covariance.integrator = gaussian::CovarianceIntegrator::cayley;
  sim::Simulation moving(on);
  sim::Simulation by_hand(off);
  by_hand.post_step_hooks.push_back([&](const sim::PostStepContext& c) {
    gaussian::advance_covariances(c.fluid, c.neighbors.fluid, c.kernels.fluid_grad_w,
                                  c.kernel.support_radius_m(), c.dt_s, on.covariance);
  });
  for (int k = 0; k < 5; ++k) {
    moving.step();
    by_hand.step();
  }
  EXPECT_EQ(moving.fluid().covariance_m2, by_hand.fluid().covariance_m2);
  EXPECT_NE(moving.fluid().covariance_m2, initial);  // the falling column deforms
}

TEST(CovarianceHook, StoredPairGradientsBelongToTheHooksPositions) {
  // Each step, the fused update from the step's pair table against the separate passes that
  // evaluate the kernel at the positions the hook sees: equal up to the float rounding of the
  // table (~1e-7 of L, times dt |L|), whereas a table of the positions before advection would
  // differ by the relative displacement (~0.1 of h per step) times dt |L|.
  sim::CaseSettings s = small_dam_break();
  s.covariance.enabled = false;
  sim::Simulation simulation(s);
  gaussian::CovarianceSettings settings;
  double worst = 0, moved = 0;
  simulation.post_step_hooks.push_back([&](const sim::PostStepContext& c) {
    ParticleSet evaluated = c.fluid;
    gaussian::update_covariances(evaluated, c.neighbors, c.kernel, c.dt_s, settings);
    gaussian::limit_covariance_stretch(evaluated, c.fluid.covariance_m2, c.kernel.support_radius_m(),
                                       settings.stretch_limit);
    const std::vector<Mat3> before = c.fluid.covariance_m2;
    gaussian::advance_covariances(c.fluid, c.neighbors.fluid, c.kernels.fluid_grad_w,
                                  c.kernel.support_radius_m(), c.dt_s, settings);
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double scale = before[i].norm();
      worst = std::max(worst, (c.fluid.covariance_m2[i] - evaluated.covariance_m2[i]).norm() / scale);
      moved = std::max(moved, (c.fluid.covariance_m2[i] - before[i]).norm() / scale);
    }
  });
  for (int k = 0; k < 20; ++k) simulation.step();
  EXPECT_LT(worst, 1e-5 * moved);
  EXPECT_GT(moved, 1e-4);  // the column deforms: the comparison has something to compare
}

TEST(CovarianceDynamic, AllMetricsPass) { expect_all_metrics_pass(run_covariance_dynamic({build_report_dir()})); }

}  // namespace
}  // namespace gsph::validation
