// Pins bitwise determinism across thread counts (docs/design.md#determinism): a short dam break
// run with one and with two OpenMP threads gives identical positions, velocities and pressures,
// bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "sim/simulation.h"
#include "validation/case_files.h"

namespace gsph::sim {
namespace {

ParticleSet run_steps(int threads, int steps) {
  omp_set_num_threads(threads);
  // The shipped dam break at a coarse resolution: 10 particles across the column.
  const CaseSettings settings = validation::load_shipped_case(
      "dam_break", {"fluid.particle_radius_m=0.0028575",
                    "fluid_blocks=[{\"min_m\":[0,0,0],\"max_m\":[0.05715,0.02286,0.1143]}]",
                    "boundary.box_max_m=[0.3429,0.02286,0.142875]"});
  Simulation simulation(settings);
  for (int k = 0; k < steps; ++k) simulation.step();
  return simulation.fluid();
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalDamBreak) {
  const int max_threads = omp_get_max_threads();
  const ParticleSet one = run_steps(1, 60);
  const ParticleSet two = run_steps(2, 60);
  omp_set_num_threads(max_threads);
  ASSERT_GT(one.size(), 0u);
  // Exact equality: every gather runs over fixed-order neighbour lists, reductions in index order.
  EXPECT_TRUE(bitwise_equal(one.position_m, two.position_m));
  EXPECT_TRUE(bitwise_equal(one.velocity_m_s, two.velocity_m_s));
  EXPECT_TRUE(bitwise_equal(one.pressure_pa, two.pressure_pa));
  EXPECT_TRUE(bitwise_equal(one.kappa_density, two.kappa_density));
}

}  // namespace
}  // namespace gsph::sim
