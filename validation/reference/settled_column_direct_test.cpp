// Exact pressures keep a settled hydrostatic column as still as the iterative DFSPH solve does
// (docs/validation.md#settled_column_direct_test). The column (cases/hydrostatic.json) settles with
// the iterative solve; from the same state the run then continues twice, once per solver. How still
// the column is at 10 s depends on the chaotic path from the lattice (1.0e-3 to 4.6e-3 m/s over
// harmless changes of the code), so the direct run is judged against the iterative run from the
// same state, not against an absolute rest limit, and particle-by-particle differences, which that
// motion amplifies, are printed, not checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/hydrostatic.h"

namespace gsph::validation {
namespace {

// The column is calm from about 10 s (the case's description); the comparison then runs 0.15 s,
// 100 steps past the kick allowance below (CI time: each case in about 2 min).
constexpr double kSettle_s = 10.0;
constexpr int kComparedSteps = 150;

// Largest |v_i - v'_i| over particles matched by id.
double largest_velocity_difference(const ParticleSet& a, const ParticleSet& b) {
  std::vector<Vec3> by_id(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) by_id[a.id[i]] = a.velocity_m_s[i];
  double largest = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    largest = std::max(largest, (b.velocity_m_s[i] - by_id[b.id[i]]).norm());
  return largest;
}

TEST(SettledColumnDirect, ExactPressuresKeepTheColumnAtRestAndTrackTheIterativeSolve) {
  const sim::CaseSettings iterative_case = load_shipped_case("hydrostatic");
  const sim::CaseSettings direct_case = load_shipped_case("hydrostatic", {"solver.pressure=direct"});
  sim::Simulation iterative(iterative_case);
  while (iterative.time_s() < kSettle_s * (1 - 1e-12)) iterative.step();
  sim::Simulation direct(direct_case);
  direct.restore_state(iterative.save_state());

  const double speed_limit = hydrostatic_speed_limit_m_s(iterative_case);  // printed only
  // The iterative solve stops at an average compression eta (the case's tolerance); the velocity
  // change that removes a compression eta rho0 over one step is about eta (2r) / dt (BK17 Eq. 9
  // with |sum gradW| ~ rho0 / (2r)): the margin by which the direct run may be faster.
  const double eta = iterative_case.solver.density.max_density_error_percent / 100;
  const double dt = iterative_case.time.step.max_dt_s;  // the step at rest (CFL clamp)
  const double velocity_tolerance = eta * 2 * iterative_case.fluid.particle_radius_m / dt;

  // The first direct step removes at once the compression the iterative solve leaves below its
  // average tolerance, a kick that viscosity damps on the particle scale in (2r)^2 / nu (10 steps
  // here); after five such times the direct run must be no faster than the iterative one, to
  // within that margin.
  const double viscous_time_s =
      std::pow(2 * iterative_case.fluid.particle_radius_m, 2) / iterative_case.fluid.kinematic_viscosity_m2_s;
  const int kick_steps = static_cast<int>(std::ceil(5 * viscous_time_s / dt));

  double kick_speed = 0, settled_speed = 0, iterative_settled_speed = 0, largest_density_error = 0;
  double first_step_difference = 0;
  for (int k = 0; k < kComparedSteps; ++k) {
    const sim::StepStats& a = iterative.step();
    const sim::StepStats& b = direct.step();
    ASSERT_DOUBLE_EQ(a.time_s, b.time_s);
    if (k == 0) first_step_difference = largest_velocity_difference(iterative.fluid(), direct.fluid());
    double& speed = k < kick_steps ? kick_speed : settled_speed;
    speed = std::max(speed, b.max_speed_m_s);
    if (k >= kick_steps) iterative_settled_speed = std::max(iterative_settled_speed, a.max_speed_m_s);
    largest_density_error = std::max(largest_density_error, b.density.final_error_percent);
  }
  const double end_difference = largest_velocity_difference(iterative.fluid(), direct.fluid());
  std::cout << "settled at " << kSettle_s << " s, then " << kComparedSteps << " steps\n"
            << "direct: largest speed in the first " << kick_steps << " steps " << kick_speed
            << " m/s, after them " << settled_speed << " m/s; iterative after them "
            << iterative_settled_speed << " m/s (the case's rest limit " << speed_limit << ")\n"
            << "largest velocity difference after the first step (the kick) " << first_step_difference
            << " m/s, at the end " << end_difference << " m/s (margin " << velocity_tolerance << ")\n"
            << "largest direct density error " << largest_density_error << " %\n";
  EXPECT_LE(settled_speed, iterative_settled_speed + velocity_tolerance);
  // Round-off: the direct solve leaves rho* = rho0 to about 1e-16 rho0 per neighbour term. This
  // row is the one a wrong pressure fails: direct pressures scaled by 0.98 (tried, over 250 steps)
  // left 1.6e-4 % here and changed the velocity difference by 6e-8 m/s (each next step corrects).
  EXPECT_LE(largest_density_error, 1e-10);
}

}  // namespace
}  // namespace gsph::validation
