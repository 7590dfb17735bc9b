// The errors of the state a step leaves (sph/state_errors.h), on a lattice block whose densities
// and velocities are known: catches a compression taken with the wrong sign, a mean over the
// wrong particles, and a divergence of the wrong sign or without dt.
#include "sph/state_errors.h"

#include <gtest/gtest.h>

#include "sph/boundary_akinci2012.h"
#include "sph/density_and_factor.h"
#include "sph/kernels.h"
#include "sph/neighborhood.h"

namespace gsph::sph {
namespace {

struct Block {
  ParticleSet fluid;
  BoundaryParticles boundary;
  Neighborhood neighbors;
  PairKernels pairs;
  std::vector<double> factor;
};

// An n^3 lattice of spacing 0.01 m with mass rho0 spacing^3, densities by summation.
Block make_block(const Kernel& kernel, int n) {
  Block b;
  b.fluid.resize(static_cast<std::size_t>(n * n * n));
  for (int k = 0; k < n * n * n; ++k) {
    b.fluid.position_m[k] = 0.01 * Vec3(k % n, k / n % n, k / (n * n));
    b.fluid.mass_kg[k] = 1000 * 1e-6;
  }
  update_neighbors(b.neighbors, b.fluid.position_m, nullptr, b.boundary.position_m,
                   kernel.support_radius_m());
  compute_pair_kernels(b.pairs, kernel, b.fluid.position_m, b.fluid.mass_kg, b.boundary.position_m,
                       b.neighbors);
  compute_density_and_factor(b.fluid, {b.neighbors, b.pairs, b.boundary.mass_kg}, b.factor);
  return b;
}

TEST(StateErrors, CompressionCountsOnlyParticlesAboveRestDensity) {
  const Kernel kernel(KernelType::cubic_spline, 0.02);
  Block b = make_block(kernel, 4);
  for (std::size_t i = 0; i < b.fluid.size(); ++i) b.fluid.density_kg_m3[i] = 1000;
  b.fluid.density_kg_m3[0] = 1010;  // +1 %
  b.fluid.density_kg_m3[1] = 1030;  // +3 %
  b.fluid.density_kg_m3[2] = 900;   // expansion: no error
  const StateErrors e = measure_state_errors(b.fluid, {b.neighbors, b.pairs, b.boundary.mass_kg},
                                             1e-3, 1000);
  EXPECT_NEAR(e.mean_compression_percent, (1.0 + 3.0) / 64, 1e-12);
  EXPECT_NEAR(e.max_compression_percent, 3.0, 1e-12);
  EXPECT_EQ(e.mean_divergence_percent, 0.0);  // at rest
}

// v = -c x compresses at rate Drho/Dt = rho0 3c in the interior (continuity, div v = -3c); the SPH
// rate sum_j m_j (v_i - v_j).gradW_ij reproduces it to the lattice's first moment (1.02 on the
// 2r lattice, kernel_moments) for particles with a full support. Expansion (v = +c x) is no error.
TEST(StateErrors, DivergenceIsTheCompressiveDensityRateTimesDt) {
  const Kernel kernel(KernelType::cubic_spline, 0.02);
  const int n = 9;
  const double c = 0.5, dt = 1e-3;
  Block b = make_block(kernel, n);
  const StepPairs pairs{b.neighbors, b.pairs, b.boundary.mass_kg};
  for (std::size_t i = 0; i < b.fluid.size(); ++i) b.fluid.velocity_m_s[i] = -c * b.fluid.position_m[i];
  const StateErrors compressing = measure_state_errors(b.fluid, pairs, dt, 1000);
  // Every particle's rate is positive; the interior ones have 3 c rho0 (x 1.02): the mean lies
  // between the interior value's share and 1.1 times the interior value.
  const double interior_percent = 100 * 3 * c * dt;
  EXPECT_GT(compressing.mean_divergence_percent, 0.3 * interior_percent);
  EXPECT_LT(compressing.mean_divergence_percent, 1.1 * interior_percent);
  for (std::size_t i = 0; i < b.fluid.size(); ++i) b.fluid.velocity_m_s[i] = c * b.fluid.position_m[i];
  EXPECT_EQ(measure_state_errors(b.fluid, pairs, dt, 1000).mean_divergence_percent, 0.0);
}

}  // namespace
}  // namespace gsph::sph
