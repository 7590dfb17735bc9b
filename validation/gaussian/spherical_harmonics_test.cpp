// Pins gaussian/spherical_harmonics.h: the 3DGS real SH basis is orthonormal on the sphere, takes
// the textbook values on the axes, and sh_to_color adds 0.5 and clamps at 0.
#include "gaussian/spherical_harmonics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace gsph::gaussian {
namespace {

struct QuadratureNode {
  double x;
  double weight;
};

// Gauss-Legendre nodes on [-1, 1] by Newton iteration on P_n (exact for polynomials of degree 2n-1).
std::vector<QuadratureNode> gauss_legendre(int n) {
  std::vector<QuadratureNode> nodes;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    nodes.push_back({x, 2 / ((1 - x * x) * derivative * derivative)});
  }
  return nodes;
}

TEST(SphericalHarmonics, RealBasisIsOrthonormalByQuadrature) {
  // Y_i Y_j has degree <= 6 in (x, y, z): 8 Gauss-Legendre nodes in z (exact to degree 15) times
  // 16 equal steps in phi (exact for trigonometric degree < 16) integrate it exactly, so the only
  // error is double round-off over 128 nodes (~1e-15); 1e-12 leaves room for that.
  const std::vector<QuadratureNode> nodes = gauss_legendre(8);
  const int n_phi = 16;
  double gram[kMaxShCoefficients][kMaxShCoefficients] = {};
  for (const QuadratureNode& node : nodes) {
    const double sin_theta = std::sqrt(1 - node.x * node.x);
    for (int p = 0; p < n_phi; ++p) {
      const double phi = 2 * std::numbers::pi * p / n_phi;
      const Vec3 direction(sin_theta * std::cos(phi), sin_theta * std::sin(phi), node.x);
      const auto basis = sh_basis(3, direction);
      const double weight = node.weight * 2 * std::numbers::pi / n_phi;
      for (int i = 0; i < kMaxShCoefficients; ++i)
        for (int j = 0; j < kMaxShCoefficients; ++j) gram[i][j] += weight * basis[i] * basis[j];
    }
  }
  for (int i = 0; i < kMaxShCoefficients; ++i)
    for (int j = 0; j < kMaxShCoefficients; ++j)
      EXPECT_NEAR(gram[i][j], i == j ? 1.0 : 0.0, 1e-12) << "i=" << i << " j=" << j;
}

TEST(SphericalHarmonics, AxisValuesMatchTextbookFormulas) {
  // On +z only the m = 0 functions survive, Y_l^0(+z) = sqrt((2l+1)/(4 pi)); on +x the 3DGS signs
  // give -sqrt(3/4pi) (k=3), -sqrt(5/16pi) (k=6), sqrt(15/16pi) (k=8), sqrt(21/32pi) (k=13),
  // -sqrt(35/32pi) (k=15). The constants are printed to 16-17 digits: 1e-14 is their round-off.
  const double pi = std::numbers::pi;
  const auto on_z = sh_basis(3, Vec3(0, 0, 1));
  const int m0_index[4] = {0, 2, 6, 12};
  for (int l = 0; l <= 3; ++l) EXPECT_NEAR(on_z[m0_index[l]], std::sqrt((2 * l + 1) / (4 * pi)), 1e-14);
  for (int k = 0; k < kMaxShCoefficients; ++k) {
    if (k == 0 || k == 2 || k == 6 || k == 12) continue;
    EXPECT_EQ(on_z[k], 0.0) << "k=" << k;
  }
  const auto on_x = sh_basis(3, Vec3(1, 0, 0));
  EXPECT_NEAR(on_x[3], -std::sqrt(3 / (4 * pi)), 1e-14);
  EXPECT_NEAR(on_x[6], -std::sqrt(5 / (16 * pi)), 1e-14);
  EXPECT_NEAR(on_x[8], std::sqrt(15 / (16 * pi)), 1e-14);
  EXPECT_NEAR(on_x[13], std::sqrt(21 / (32 * pi)), 1e-14);
  EXPECT_NEAR(on_x[15], -std::sqrt(35 / (32 * pi)), 1e-14);
  const auto on_y = sh_basis(3, Vec3(0, 1, 0));
  EXPECT_NEAR(on_y[1], -std::sqrt(3 / (4 * pi)), 1e-14);
  EXPECT_NEAR(on_y[8], -std::sqrt(15 / (16 * pi)), 1e-14);
  EXPECT_NEAR(on_y[9], std::sqrt(35 / (32 * pi)), 1e-14);  // -C3_0 * y^3 with C3_0 < 0
}

TEST(SphericalHarmonics, LowerDegreeIgnoresHigherBands) {
  const auto basis = sh_basis(1, Vec3(0.6, 0, 0.8));
  for (int k = 4; k < kMaxShCoefficients; ++k) EXPECT_EQ(basis[k], 0.0);
}

TEST(SphericalHarmonics, ColorIsBasisDotCoefficientsPlusHalfClampedAtZero) {
  // Float evaluation against a double sum: 16 float products of O(1) values, error < 16 * 6e-8.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coefficient(-1.0f, 1.0f);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<float> coeffs(kMaxShCoefficients * 3);
    for (float& c : coeffs) c = coefficient(rng);
    const Vec3 direction = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    for (int degree = 0; degree <= 3; ++degree) {
      const auto basis = sh_basis(degree, direction);
      const Eigen::Vector3f color = sh_to_color(degree, coeffs.data(), direction);
      for (int channel = 0; channel < 3; ++channel) {
        double sum = 0.5;
        for (int k = 0; k < sh_coefficient_count(degree); ++k) sum += basis[k] * coeffs[3 * k + channel];
        EXPECT_NEAR(color[channel], std::max(0.0, sum), 1e-6);
      }
    }
  }
}

TEST(SphericalHarmonics, DcFromColorRoundTrips) {
  // One float multiply and one divide each way: a few ulp of 1, well below 1e-6.
  const Eigen::Vector3f color(0.1f, 0.5f, 0.9f);
  const Eigen::Vector3f dc = sh_dc_from_color(color);
  const float coeffs[3] = {dc.x(), dc.y(), dc.z()};
  for (const Vec3& direction : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0.6, 0.8)})
    EXPECT_LT((sh_to_color(0, coeffs, direction) - color).cwiseAbs().maxCoeff(), 1e-6f);
}

}  // namespace
}  // namespace gsph::gaussian
