// Pins the selectable direct solver (src/reference/direct_density_solve.h): the case key
// solver.pressure chooses it, and on a jittered block it returns a complementary solution
// (q >= 0, active particles at rho* = rho0, clamped ones uncompressed) with a stable active set.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "reference/direct_density_solve.h"
#include "sim/case_settings.h"
#include "validation/density_solve_capture.h"
#include "validation/implicit_pressure.h"

namespace gsph::validation {
namespace {

TEST(DirectDensitySolve, CaseKeySelectsTheSolver) {
  EXPECT_EQ(sim::read_case(nlohmann::json::parse(R"({"solver": {"pressure": "direct"}})"), "t.json")
                .solver.pressure,
            sim::PressureSolver::direct);
  EXPECT_EQ(sim::read_case(nlohmann::json::parse("{}"), "t.json").solver.pressure,
            sim::PressureSolver::iterative);
  EXPECT_THROW(sim::read_case(nlohmann::json::parse(R"({"solver": {"pressure": "exact"}})"), "t.json"),
               InputError);
}

TEST(DirectDensitySolve, JitteredBlockSolutionIsComplementary) {
  const CapturedDensitySolve c =
      capture_density_solve(implicit_pressure_scenes::jittered_block(true), 0);
  ParticleSet fluid = c.fluid;
  reference::DirectDensitySolveDetails details;
  const reference::DirectDensitySolveSettings settings;
  const sph::SolveReport report = reference::solve_density_direct(
      fluid, c.pairs(), c.dt_s, c.rest_density_kg_m3, settings, &details);
  EXPECT_TRUE(report.converged);
  EXPECT_TRUE(details.active_set_stable);
  EXPECT_GT(details.active_particles, 0u);
  // Relative residual of a well-posed sparse solve: cond * eps; 1e-10 is the bound of
  // docs/validation.md#implicit_pressure.
  EXPECT_LE(details.relative_residual, 1e-10);
  const reference::Vector e =
      reference::predicted_density_error(fluid, c.pairs(), c.dt_s, c.rest_density_kg_m3);
  // Round-off of rho* = rho + dt s: ~100 eps rho0 (a sum over ~50 neighbour terms); clamped
  // particles may be compressed by at most the activation threshold.
  const double round_off = 100 * std::numeric_limits<double>::epsilon() * c.rest_density_kg_m3;
  const double threshold = settings.activation_error_percent / 100 * c.rest_density_kg_m3;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const double q = fluid.kappa_density[i];
    ASSERT_GE(q, 0.0) << "particle " << i;
    if (q > 0)
      EXPECT_LE(std::abs(e[i]), round_off + 1e-10 * c.rest_density_kg_m3) << "active particle " << i;
    else
      EXPECT_LE(e[i], threshold + round_off) << "clamped particle " << i;
  }
}

}  // namespace
}  // namespace gsph::validation
