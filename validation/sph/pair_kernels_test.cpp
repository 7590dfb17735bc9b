// Pins the pair table of a step: each stored gradient is Kernel::gradient rounded once to
// PairGradient, the densities take Kernel::pair_terms' W, and the per-particle fluid sums are exactly (bitwise) the sums over the stored
// table that a separate pass would take, so that fusing them into the table's pass changes no
// density and no DFSPH factor.
#include <gtest/gtest.h>

#include <random>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::sph {
namespace {

TEST(PairKernels, FluidSumsAreTheSumsOverTheStoredTable) {
  const Kernel kernel(KernelType::cubic_spline, 0.02);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-2e-3, 2e-3), mass(0.5e-3, 2e-3);
  ParticleSet fluid;
  fluid.resize(512);
  for (int k = 0; k < 512; ++k) {
    fluid.position_m[k] = Vec3(0.01 * (k % 8), 0.01 * (k / 8 % 8), 0.01 * (k / 64)) +
                          Vec3(jitter(rng), jitter(rng), jitter(rng));
    fluid.mass_kg[k] = mass(rng);  // unequal masses: each term carries its own m_j
  }
  Neighborhood neighbors;
  update_neighbors(neighbors, fluid.position_m, nullptr, {}, kernel.support_radius_m());
  PairKernels pairs;
  compute_pair_kernels(pairs, kernel, fluid.position_m, fluid.mass_kg, {}, neighbors);
  ASSERT_EQ(pairs.fluid_sums.size(), fluid.size());
  ASSERT_EQ(pairs.fluid_grad_w.size(), neighbors.fluid.indices.size());
  std::size_t rounded_differently = 0;
  for (Index i = 0; i < fluid.size(); ++i) {
    double density = fluid.mass_kg[i] * kernel.value_at_zero();
    Vec3 mass_grad_sum = Vec3::Zero();
    double mass_grad_squares = 0;
    for (Index k = neighbors.fluid.offsets[i]; k < neighbors.fluid.offsets[i + 1]; ++k) {
      const Index j = neighbors.fluid.indices[k];
      const Vec3 r_ij = fluid.position_m[i] - fluid.position_m[j];
      const Vec3 exact = kernel.gradient(r_ij);
      // Rounded once: within half an ulp of float per component (2^-24 relative).
      for (int d = 0; d < 3; ++d)
        EXPECT_LE(std::abs(pairs.fluid_grad_w[k][d] - exact[d]), 0x1p-24 * std::abs(exact[d]));
      rounded_differently += pairs.fluid_grad_w[k].cast<double>() != exact;
      density += fluid.mass_kg[j] * kernel.pair_terms(r_ij.norm()).value;
      const Vec3 g = fluid.mass_kg[j] * pairs.fluid_grad_w[k].cast<double>();
      mass_grad_sum += g;
      mass_grad_squares += g.squaredNorm();
    }
    const FluidPairSums& sums = pairs.fluid_sums[i];
    EXPECT_EQ(sums.density_kg_m3, density) << i;
    EXPECT_EQ(sums.mass_grad_sum, mass_grad_sum) << i;
    EXPECT_EQ(sums.mass_grad_squares, mass_grad_squares) << i;
  }
  // The table is single precision, not the double gradient (else the test above proves nothing).
  EXPECT_GT(rounded_differently, neighbors.fluid.indices.size() / 2);
}

}  // namespace
}  // namespace gsph::sph
