// The covariance stretch limit (gaussian/covariance_stretch_limit.h): caps a Gaussian's longest
// axis and its anisotropy, never below its shape before the step, and leaves axes' directions and
// Gaussians within the bounds alone.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/covariance.h"
#include "gaussian/covariance_stretch_limit.h"
#include "gaussian/covariance_update.h"

namespace gsph::gaussian {
namespace {

constexpr double kRadius = 5e-3;
constexpr double kSupport = 4 * kRadius;  // h = 4r: the default cap is 0.5 h = 2r
// Eigen-decomposition and re-assembly of a 3x3 SPD matrix: a few ulps of its largest entry.
constexpr double kRoundOff = 1e-12;

ParticleSet one_particle(const Mat3& sigma) {
  ParticleSet p;
  p.resize(1);
  p.covariance_m2[0] = sigma;
  return p;
}

Vec3 variances(const Mat3& sigma) {
  return Eigen::SelfAdjointEigenSolver<Mat3>(sigma, Eigen::EigenvaluesOnly).eigenvalues();
}

Mat3 rotation() {
  return Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
}

TEST(CovarianceStretchLimit, LeavesGaussiansWithinTheBoundsUntouched) {
  const Mat3 before = kRadius * kRadius * Mat3::Identity();
  const Mat3 after = rotation() * Vec3(1.5, 1.0, 0.8).cwiseAbs2().asDiagonal() * rotation().transpose() *
                     (kRadius * kRadius);
  ParticleSet p = one_particle(after);
  EXPECT_EQ(limit_covariance_stretch(p, {before}, kSupport, {}), 0u);
  EXPECT_EQ(p.covariance_m2[0], after);  // bitwise: nothing to bound
}

TEST(CovarianceStretchLimit, CapsTheLongestAxisAndKeepsItsDirection) {
  const Mat3 before = kRadius * kRadius * Mat3::Identity();
  const Mat3 R = rotation();
  const Mat3 after = R * Vec3(3.0, 1.0, 1.0).cwiseAbs2().asDiagonal() * R.transpose() * (kRadius * kRadius);
  ParticleSet p = one_particle(after);
  EXPECT_EQ(limit_covariance_stretch(p, {before}, kSupport, {}), 1u);
  const Vec3 v = variances(p.covariance_m2[0]);
  const double cap = std::pow(2 * kRadius, 2);
  EXPECT_NEAR(v[2], cap, kRoundOff * cap);
  EXPECT_NEAR(v[0], kRadius * kRadius, kRoundOff * cap);  // the short axes were within the bounds
  EXPECT_NEAR(v[1], kRadius * kRadius, kRoundOff * cap);
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(p.covariance_m2[0]);
  EXPECT_NEAR(std::abs(eigen.eigenvectors().col(2).dot(R.col(0))), 1.0, 1e-9);
}

TEST(CovarianceStretchLimit, NeverShrinksAGaussianThatStartedBeyondTheBound) {
  // A trained surface splat 5r long and 50:1 flat: the update may not grow it, and it keeps its shape.
  const Mat3 before = Vec3(5.0, 5.0, 0.1).cwiseAbs2().asDiagonal() * (kRadius * kRadius);
  const Mat3 after = Vec3(6.0, 5.0, 0.1).cwiseAbs2().asDiagonal() * (kRadius * kRadius);
  ParticleSet p = one_particle(after);
  EXPECT_EQ(limit_covariance_stretch(p, {before}, kSupport, {}), 1u);
  const Vec3 v = variances(p.covariance_m2[0]);
  const double scale = 25 * kRadius * kRadius;
  EXPECT_NEAR(v[2], scale, kRoundOff * scale);
  EXPECT_NEAR(v[1], scale, kRoundOff * scale);
  EXPECT_NEAR(v[0], 0.01 * kRadius * kRadius, kRoundOff * scale);  // anisotropy 50 = its own
}

TEST(CovarianceStretchLimit, RaisesTheShortAxesOfASheet) {
  const Mat3 before = kRadius * kRadius * Mat3::Identity();
  const Mat3 after = Vec3(1.0, 1.0, 0.1).cwiseAbs2().asDiagonal() * (kRadius * kRadius);
  ParticleSet p = one_particle(after);
  EXPECT_EQ(limit_covariance_stretch(p, {before}, kSupport, {}), 1u);
  const Vec3 v = variances(p.covariance_m2[0]);
  const double scale = kRadius * kRadius;
  EXPECT_NEAR(v[0], scale / 16, kRoundOff * scale);  // max_anisotropy 4: (r / 4)^2
  EXPECT_NEAR(v[2], scale, kRoundOff * scale);
}

TEST(CovarianceStretchLimit, BoundsAThousandStepsOfSteadyStretching) {
  // Uniaxial extension L = diag(e, -e/2, -e/2) at e = 50 1/s for 1000 steps of 1 ms: unbounded,
  // the long axis grows by exp(50) (implicit Euler: (1 - 0.05)^-1000); bounded, it stops at 2r.
  ParticleSet bounded = one_particle(kRadius * kRadius * Mat3::Identity());
  ParticleSet free = bounded;
  const double e = 50;
  const std::vector<Mat3> gradient{Vec3(e, -e / 2, -e / 2).asDiagonal()};
  const CovarianceSettings settings;
  for (int step = 0; step < 1000; ++step) {
    const std::vector<Mat3> before = bounded.covariance_m2;
    update_covariances_with_gradients(bounded, gradient, 1e-3, settings);
    limit_covariance_stretch(bounded, before, kSupport, settings.stretch_limit);
    update_covariances_with_gradients(free, gradient, 1e-3, settings);
  }
  const Vec3 v = variances(bounded.covariance_m2[0]);
  const double cap = std::pow(2 * kRadius, 2);
  EXPECT_NEAR(v[2], cap, kRoundOff * cap);
  EXPECT_NEAR(v[0], cap / 16, kRoundOff * cap);  // the thin axes held at anisotropy 4
  EXPECT_GT(variances(free.covariance_m2[0])[2], 1e6 * cap);  // what the limit prevents
}

TEST(CovarianceStretchLimit, DisabledChangesNothing) {
  const Mat3 after = Vec3(9.0, 1.0, 1.0).cwiseAbs2().asDiagonal() * (kRadius * kRadius);
  ParticleSet p = one_particle(after);
  CovarianceStretchLimit off;
  off.enabled = false;
  EXPECT_EQ(limit_covariance_stretch(p, {kRadius * kRadius * Mat3::Identity()}, kSupport, off), 0u);
  EXPECT_EQ(p.covariance_m2[0], after);
}

}  // namespace
}  // namespace gsph::gaussian

namespace gsph::gaussian {
namespace {

// The cheap bound may only skip what the eigen-decomposition would skip: over random SPD
// matrices around the bounds, "certainly within" implies within by the solver's eigenvalues, and
// it does prove the seeded sphere and mildly stretched Gaussians within (where it saves the work).
TEST(CovarianceStretchLimit, CheapBoundOnlySkipsGaussiansWithinTheBounds) {
  const double largest = std::pow(2 * kRadius, 2), ratio = 16;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int proven = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 scale = Vec3(2.2 + 0.3 * u(rng), 1.0 + 0.8 * u(rng), 0.6 + 0.5 * u(rng)) * kRadius;
    const Mat3 sigma = covariance_from_scale_rotation(
        scale, Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng) + 1e-3));
    const Vec3 v = variances(sigma);
    const bool within = v[2] <= largest && v[0] * ratio >= v[2];
    const bool cheap = certainly_within_absolute_bounds(sigma, largest, ratio);
    if (cheap) ++proven;
    if (!within) ++outside;
    EXPECT_FALSE(cheap && !within) << trial;
  }
  EXPECT_GT(outside, 1000);  // the trials straddle the bounds
  EXPECT_GT(proven, 500);  // 786 of the 20000 trials are proven within
  EXPECT_TRUE(certainly_within_absolute_bounds(kRadius * kRadius * Mat3::Identity(), largest, ratio));
  const Mat3 stretched = rotation() * Vec3(1.5, 1.0, 0.8).cwiseAbs2().asDiagonal() *
                         rotation().transpose() * (kRadius * kRadius);
  EXPECT_TRUE(certainly_within_absolute_bounds(stretched, largest, ratio));
  EXPECT_FALSE(certainly_within_absolute_bounds(-stretched, largest, ratio));  // not positive definite
}

}  // namespace
}  // namespace gsph::gaussian
