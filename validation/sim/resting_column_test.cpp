// A column brought to rest must not be kicked by the next step's density solve. The reference
// implementation's warm start (sph/jacobi_update.h, rule "compressed") gives about half of the
// particles last step's pressure and their neighbours none, and the compression-only iteration
// cannot take back what that pushes; the hydrostatic case warm-starts every particle ("all").
#include <gtest/gtest.h>

#include <string>

#include "sim/simulation.h"
#include "validation/case_files.h"

namespace gsph::validation {
namespace {

TEST(RestingColumn, OneStepFromRestStaysBelowFreeFall) {
  const double dt = 1e-3;
  // At the case's nu = 1e-2 and 0.005 % the viscosity hides much of the kick (measured: 2.3e-3 m/s
  // with every particle warm-started, 5.6e-3 m/s with the compressed-only rule, both below the
  // bound), so the column runs at a tenth of that viscosity and the paper's 0.01 %.
  sim::Simulation simulation(load_shipped_case(
      "hydrostatic", {"time.mode=fixed", "time.dt_s=" + std::to_string(dt),
                      "fluid.kinematic_viscosity_m2_s=1e-3",
                      "solver.density.max_density_error_percent=0.01"}));
  while (simulation.time_s() < 1.5 - 1e-9) simulation.step();
  for (Vec3& v : simulation.fluid().velocity_m_s) v.setZero();
  const double speed = simulation.step().max_speed_m_s;
  // From rest, gravity alone gives every particle g dt; a solve that only counters compression can
  // add to that only the correction of the density error left by the last step (<= 0.01 % on
  // average, about 1e-3 m/s here). Anything faster than free fall is energy the solve put in.
  // Measured: 1.1e-3 m/s with every particle warm-started, 0.034 m/s with the compressed-only rule.
  RecordProperty("max_speed_m_s", std::to_string(speed));
  EXPECT_LT(speed, simulation.settings().gravity_m_s2.norm() * dt);
}

}  // namespace
}  // namespace gsph::validation
