// The divergence guard's rule for a diverging solve: a final average error above any fluid state
// stops the run at the step it happens, where the stall rule would wait for several steps (and
// the box clamp would meanwhile pile the particles into the container's faces).
#include "sim/divergence_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.h"
#include "sim/case_settings.h"
#include "sim/simulation.h"
#include "validation/case_files.h"

namespace gsph::sim {
namespace {

ParticleSet resting_particles() {
  ParticleSet particles;
  particles.resize(2);
  return particles;
}

sph::SolveReport report_with_final_error(double percent) {
  sph::SolveReport report;
  report.iterations = 3;  // below the iteration limit: the stall rule does not apply
  report.initial_error_percent = 0.1;
  report.final_error_percent = percent;
  return report;
}

std::string guard_message(double density_error_percent, double divergence_error_percent) {
  GuardState state;
  const SolveLimits limits{100, 0.01};
  try {
    check_divergence(state, GuardSettings{}, 7, resting_particles(), nullptr, nullptr,
                     report_with_final_error(density_error_percent), limits,
                     report_with_final_error(divergence_error_percent), limits);
  } catch (const DivergenceError& e) {
    return e.what();
  }
  return "";
}

TEST(DivergenceGuard, StopsAtOnceWhenASolveEndsAboveAnyFluidState) {
  // The default limit is 100 % of rho0 (divergence_guard.h): just below it passes, above it stops.
  EXPECT_EQ(guard_message(99.0, 0.0), "");
  EXPECT_NE(guard_message(101.0, 0.0).find("step 7: the density solve diverged"), std::string::npos);
  EXPECT_NE(guard_message(0.0, 1e24).find("the divergence solve diverged"), std::string::npos);
  EXPECT_NE(guard_message(std::nan(""), 0.0).find("density solve diverged"), std::string::npos);
}

TEST(DivergenceGuard, StopsTheHydrostaticColumnWhoseMirroredWallSolveDiverges) {
  // Measured: with the mirrored wall pressure at h = 6r the first density solve's error grows by
  // about 1.7x per iteration, to 1.2e24 % at its 100 iterations; the box clamp then pressed every
  // particle into the walls and the run went on at rest, with zero speed and zero error.
  const CaseSettings settings = load_case(
      validation::case_file_path("hydrostatic"),
      {"fluid.support_radius_factor=6", "boundary.akinci2012.layers=3", "time.end_time_s=0.01"});
  Simulation simulation(settings);
  try {
    simulation.step();
    FAIL() << "the first step did not stop";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("step 1: the density solve diverged"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gsph::sim
