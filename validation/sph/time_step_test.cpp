// Pins the CFL time step against its closed form, dt = cfl_factor * 0.4 * 2r / max_i |v_i + dt_prev
// a_i| clamped to [min_dt_s, max_dt_s] (SPlisHSPlasH's rule, sph/time_step.h), on states whose
// largest predicted speed is known: a wrong length (r or 4r for the spacing 2r) or a dropped
// acceleration term changes dt by a factor, far beyond the 1e-15 round-off allowed here.
#include <gtest/gtest.h>

#include <vector>

#include "sph/time_step.h"

namespace gsph::sph {
namespace {

constexpr double kRadius_m = 0.01;

TimeStepSettings cfl_settings() {
  TimeStepSettings s;
  s.mode = TimeStepMode::cfl;
  s.cfl_factor = 0.5;
  s.min_dt_s = 1e-6;
  s.max_dt_s = 1.0;
  return s;
}

ParticleSet moving(const std::vector<Vec3>& velocities) {
  ParticleSet p;
  p.resize(velocities.size());
  p.velocity_m_s = velocities;
  return p;
}

TEST(TimeStep, CflStepIsTheFractionOfASpacingAtTheLargestSpeed) {
  const ParticleSet p = moving({{0.1, 0, 0}, {0, -2, 0}, {0.3, 0.4, 0}});
  const std::vector<Vec3> no_accel(3, Vec3::Zero());
  const double dt = choose_time_step(cfl_settings(), p, no_accel, 1e-3, kRadius_m);
  EXPECT_NEAR(dt, 0.5 * 0.4 * (2 * kRadius_m) / 2.0, 1e-15);  // 0.002 s
}

TEST(TimeStep, CflSpeedIncludesTheLastStepsAcceleration) {
  // At rest, falling under 10 m/s^2 for the last step's 0.01 s: the predicted speed is 0.1 m/s.
  const ParticleSet p = moving({{0, 0, 0}, {0, 0, 0}});
  const std::vector<Vec3> gravity(2, Vec3(0, 0, -10));
  const double dt = choose_time_step(cfl_settings(), p, gravity, 0.01, kRadius_m);
  EXPECT_NEAR(dt, 0.5 * 0.4 * (2 * kRadius_m) / 0.1, 1e-15);  // 0.04 s
}

TEST(TimeStep, CflStepIsClampedAndAFixedStepIsTheSetting) {
  TimeStepSettings s = cfl_settings();
  s.max_dt_s = 1e-3;
  const ParticleSet slow = moving({{1e-3, 0, 0}});
  const std::vector<Vec3> no_accel(1, Vec3::Zero());
  EXPECT_EQ(choose_time_step(s, slow, no_accel, 1e-3, kRadius_m), 1e-3);
  s.min_dt_s = 1e-4;
  const ParticleSet fast = moving({{1e3, 0, 0}});
  EXPECT_EQ(choose_time_step(s, fast, no_accel, 1e-3, kRadius_m), 1e-4);
  s.mode = TimeStepMode::fixed;
  s.dt_s = 7e-4;
  EXPECT_EQ(choose_time_step(s, fast, no_accel, 1e-3, kRadius_m), 7e-4);
}

}  // namespace
}  // namespace gsph::sph
