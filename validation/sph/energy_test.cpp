// The fluid's mechanical energy (sph/energy.h) against its closed form on two particles: catches a
// kinetic energy without its 1/2 and a potential energy measured with the wrong sign (height
// counted along gravity), the bugs that would hide an energy rise in stats.csv and the regime cases.
#include "sph/energy.h"

#include <gtest/gtest.h>

namespace gsph::sph {
namespace {

TEST(FluidEnergy, KineticAndPotentialEnergyOfTwoParticlesInClosedForm) {
  ParticleSet p;
  p.resize(2);
  p.mass_kg = {2.0, 3.0};
  p.position_m = {Vec3(0, 0, 1.5), Vec3(1, 0, -0.5)};
  p.velocity_m_s = {Vec3(3, 4, 0), Vec3(0, 0, -2)};
  const FluidEnergy e = fluid_energy(p, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(e.kinetic_j, 0.5 * 2.0 * 25.0 + 0.5 * 3.0 * 4.0);  // 31 J
  EXPECT_DOUBLE_EQ(e.potential_j, 9.81 * (2.0 * 1.5 + 3.0 * -0.5));  // m g z: higher is more
  EXPECT_DOUBLE_EQ(e.total_j(), e.kinetic_j + e.potential_j);
}

}  // namespace
}  // namespace gsph::sph
