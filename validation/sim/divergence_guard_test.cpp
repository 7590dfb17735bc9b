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

GuardLimits no_container_limits() {
  GuardLimits limits;
  limits.density = {100, 0.01};
  limits.divergence = {100, 0.01};
  return limits;
}

std::string guard_message(double density_error_percent, double divergence_error_percent,
                          const ParticleSet& particles = resting_particles(),
                          const GuardLimits& limits = no_container_limits()) {
  GuardState state;
  try {
    check_divergence(state, GuardSettings{}, limits, 7, particles,
                     report_with_final_error(density_error_percent),
                     report_with_final_error(divergence_error_percent));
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

TEST(DivergenceGuard, LimitsComeFromTheCase) {
  CaseSettings settings;
  settings.boundary.box_min_m = Vec3(-1, -2, -3);
  settings.boundary.box_max_m = Vec3(1, 2, 3);
  settings.solver.density.max_iterations = 7;
  settings.solver.density.max_density_error_percent = 0.02;
  settings.solver.divergence.max_iterations = 9;
  settings.solver.divergence.max_divergence_error_percent = 0.3;
  const GuardLimits limits = guard_limits(settings);
  EXPECT_TRUE(limits.has_container);  // the default model, aabb
  EXPECT_EQ(limits.box_min_m, Vec3(-1, -2, -3));
  EXPECT_EQ(limits.box_max_m, Vec3(1, 2, 3));
  EXPECT_EQ(limits.density.max_iterations, 7);
  EXPECT_EQ(limits.density.tolerance_percent, 0.02);
  EXPECT_EQ(limits.divergence.max_iterations, 9);
  EXPECT_EQ(limits.divergence.tolerance_percent, 0.3);
  settings.boundary.model = BoundaryModel::none;
  EXPECT_FALSE(guard_limits(settings).has_container);
}

TEST(DivergenceGuard, StopsAParticleFarOutsideTheContainerOnlyWhenThereIsOne) {
  ParticleSet particles = resting_particles();
  particles.position_m[1] = Vec3(0, 0, 5);  // 4 m above the unit box, whose diagonal is 1.7 m
  GuardLimits limits = no_container_limits();
  EXPECT_EQ(guard_message(0, 0, particles, limits), "");
  limits.has_container = true;
  limits.box_max_m = Vec3::Ones();
  EXPECT_NE(guard_message(0, 0, particles, limits).find("particle 1 (id 1): left the container"),
            std::string::npos);
}

TEST(DivergenceGuard, StopsTheHydrostaticColumnWhoseMirroredWallSolveDiverges) {
  // Measured: with the mirrored wall pressure at h = 6r the first density solve's error grows by
  // about 1.7x per iteration, to 1.2e24 % at its 100 iterations; the box clamp then pressed every
  // particle into the walls and the run went on at rest, with zero speed and zero error.
  const CaseSettings settings = validation::load_shipped_case(
      "hydrostatic",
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
