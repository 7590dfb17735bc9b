// Pins the kernels' contract: normalisation, compact support, gradient = dW/dr along r_ij, and the
// continuum and lattice moments of the kernel_moments validation case.
#include "sph/kernels.h"

#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/kernel_moments.h"

namespace gsph::sph {
namespace {

class KernelTest : public ::testing::TestWithParam<KernelType> {};

TEST_P(KernelTest, ZerothMomentIsOne) {
  // The reference implementation's kernel test: midpoint quadrature on 50^3 points, |error| < 1e-5.
  const auto m = validation::continuum_moments(Kernel(GetParam(), 0.02), 50);
  EXPECT_LT(std::abs(m.zeroth_minus_one), 1e-5);
  EXPECT_LT(m.first_gradient_max, 1e-5);
}

TEST_P(KernelTest, NonNegativeAndCompact) {
  const Kernel kernel(GetParam(), 0.1);
  for (double r = 0; r < 0.2; r += 0.001) EXPECT_GE(kernel.value(r), 0.0) << r;
  EXPECT_EQ(kernel.value(0.1), 0.0);
  EXPECT_EQ(kernel.value(0.15), 0.0);
  EXPECT_EQ(kernel.gradient(Vec3(0.1, 0, 0)), Vec3::Zero());
  EXPECT_EQ(kernel.gradient(Vec3(0.07, 0.08, 0)), Vec3::Zero());
}

TEST_P(KernelTest, GradientPointsFromITowardsJ) {
  // r_ij = x_i - x_j; W decreases with distance, so grad_i W points along -r_ij.
  const Kernel kernel(GetParam(), 0.1);
  const Vec3 r_ij(0.03, -0.01, 0.02);
  EXPECT_LT(kernel.gradient(r_ij).dot(r_ij), 0.0);
  EXPECT_NEAR(kernel.gradient(r_ij).cross(r_ij).norm(), 0.0, 1e-12 * kernel.gradient(r_ij).norm());
}

TEST_P(KernelTest, GradientMatchesCentralDifference) {
  // Step 1e-6 h: truncation error O(1e-12) relative, round-off O(1e-10); 1e-6 is the limit of
  // docs/validation.md#kernel_moments.
  const auto m = validation::continuum_moments(Kernel(GetParam(), 0.02), 10);
  EXPECT_LT(m.gradient_fd_max_rel, 1e-6);
}

TEST_P(KernelTest, ScalesAsInverseCubeOfSupport) {
  const Kernel a(GetParam(), 1.0), b(GetParam(), 2.0);
  EXPECT_NEAR(a.value(0.3) / b.value(0.6), 8.0, 1e-12);
}

TEST_P(KernelTest, PairTermsEqualValueAndDerivative) {
  // pair_terms is the pair tables' rearranged form of value() and derivative() / r: equal up to
  // a few roundings. Its q = r * (1/h) may differ from r / h by an ulp, which (1 - q)^k turns into
  // a relative error of k ulp / (1 - q) near the support's edge, so the bounds are 1e-13 of each
  // term's scale (W(0) and the gradient factor at q = 0.5). Steps of h / 1000 include q = 0.5,
  // where the cubic spline changes part, and the outer part's division by q down to q = 1e-3.
  const double h = 0.05;
  const Kernel kernel(GetParam(), h);
  const double gradient_scale = std::abs(kernel.derivative(0.5) / (0.5 * h));
  for (int k = 1; k < 1000; ++k) {
    const double r = k * h / 1000;
    const Kernel::PairTerms terms = kernel.pair_terms(r);
    EXPECT_NEAR(terms.value, kernel.value(r), 1e-13 * kernel.value_at_zero()) << r;
    const double expected = kernel.derivative(r / h) / r;
    EXPECT_NEAR(terms.gradient_over_distance, expected, 1e-13 * gradient_scale) << r;
  }
  EXPECT_EQ(kernel.pair_terms(h).value, 0.0);
  EXPECT_EQ(kernel.pair_terms(h).gradient_over_distance, 0.0);
  EXPECT_EQ(kernel.pair_terms(1.5 * h).gradient_over_distance, 0.0);
  EXPECT_EQ(kernel.pair_terms(0.0).value, kernel.value_at_zero());  // no division by q there
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelTest,
                         ::testing::Values(KernelType::cubic_spline, KernelType::wendland_c2),
                         [](const auto& info) { return std::string(kernel_name(info.param)); });

TEST(CubicSpline, LatticeValuesAtTwoSpacings) {
  // Exact lattice sums (docs/validation.md#kernel_moments): 27 neighbours incl. self,
  // sum V W - 1 = -2.7534e-5, G = 1.020042 I.
  const auto m = validation::lattice_moments(KernelType::cubic_spline, 2, 0, 1);
  EXPECT_EQ(m.neighbours_including_self, 27);
  EXPECT_NEAR(m.zeroth_minus_one, -2.7534e-5, 1e-6);
  EXPECT_NEAR(m.gradient_diagonal, 1.020042, 1e-6);
  EXPECT_LT(m.gradient_off_diagonal_max, 1e-12);  // lattice symmetry, zero to round-off
}

TEST(KernelMoments, ValidationCasePasses) {
  validation::CaseOptions options{validation::build_report_dir()};
  validation::expect_all_metrics_pass(validation::run_kernel_moments(options));
}

}  // namespace
}  // namespace gsph::sph
