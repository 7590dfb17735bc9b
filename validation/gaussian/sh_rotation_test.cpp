// Pins gaussian/sh_rotation.h: the polar rotation of F (rigid F, F = R U with SPD U, simple shear
// in closed form), and SH that ride with the flow: after the covariance update has turned a
// particle by 90 degrees about z, a lobe trained along x is seen along y.
#include "gaussian/sh_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "gaussian/covariance_update.h"
#include "gaussian/spherical_harmonics.h"

namespace gsph::gaussian {
namespace {

TEST(ShRotation, PolarRotationOfRotationTimesStretch) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat3 r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    const Mat3 q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    const Mat3 u = q * Vec3(0.5, 1.0, 3.0).asDiagonal() * q.transpose();  // SPD stretch
    // Jacobi SVD is backward stable; singular values 0.5..3 are well separated: ~1e-15 error.
    EXPECT_LT((rotation_of_deformation(r * u) - r).norm(), 1e-13) << trial;
  }
}

TEST(ShRotation, PolarRotationOfSimpleShearInClosedForm) {
  // F = I + gamma e_x e_y^T: R = [[2, gamma], [-gamma, 2]] / sqrt(4 + gamma^2) in the xy plane,
  // because R^T F = [[2, gamma], [gamma, 2 + gamma^2]] / sqrt(4 + gamma^2) is symmetric positive definite.
  for (double gamma : {0.1, 1.0, 5.0}) {
    Mat3 f = Mat3::Identity();
    f(0, 1) = gamma;
    Mat3 expected = Mat3::Identity();
    const double k = std::sqrt(4 + gamma * gamma);
    expected.topLeftCorner<2, 2>() << 2 / k, gamma / k, -gamma / k, 2 / k;
    EXPECT_LT((rotation_of_deformation(f) - expected).norm(), 1e-14) << gamma;  // round-off
  }
}

TEST(ShRotation, ReflectionIsNeverReturned) {
  const Mat3 mirror = Vec3(1.0, 1.0, -0.5).asDiagonal();
  EXPECT_NEAR(rotation_of_deformation(mirror).determinant(), 1.0, 1e-15);
}

TEST(ShRotation, LobeAlongXIsSeenAlongYAfterQuarterTurnAboutZ) {
  // Degree 1, DC zero, basis_3 = -C1 x with coefficient -1: colour = 0.5 + C1 d_x in each channel.
  float coeffs[4 * 3] = {};
  for (int c = 0; c < 3; ++c) coeffs[3 * 3 + c] = -1.0f;
  // Turn the particle by the flow: v = omega e_z x x for omega N dt = pi/2, exact integrator.
  ParticleSet p;
  p.resize(1);
  Mat3 l = Mat3::Zero();
  l(0, 1) = -1.0;
  l(1, 0) = 1.0;
  CovarianceSettings settings;
  settings.integrator = CovarianceIntegrator::exponential;
  settings.track_deformation = true;
  const int steps = 100;
  const double dt = std::numbers::pi / 2 / steps;
  for (int s = 0; s < steps; ++s) update_covariances_with_gradients(p, {l}, dt, settings);
  const Mat3& f = p.deformation[0];
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY();
  const Eigen::Vector3f lobe = sh_to_color(1, coeffs, x);       // 0.5 + C1
  const Eigen::Vector3f side = sh_to_color(1, coeffs, y);       // 0.5
  const Eigen::Vector3f back = sh_to_color(1, coeffs, Vec3(-x)); // 0.5 - C1
  EXPECT_GT(lobe.x(), side.x() + 0.4f);  // C1 = 0.4886: the lobe is distinct
  // F is the rotation to 1e-14; colours are floats: 1e-6 covers float rounding of the basis.
  EXPECT_LT((sh_to_color_with_flow(1, coeffs, f, y) - lobe).norm(), 1e-6);
  EXPECT_LT((sh_to_color_with_flow(1, coeffs, f, x) - side).norm(), 1e-6);
  EXPECT_LT((sh_to_color_with_flow(1, coeffs, f, Vec3(-y)) - back).norm(), 1e-6);
  // Without deformation the colour is the plain evaluation.
  EXPECT_EQ(sh_to_color_with_flow(1, coeffs, Mat3::Identity(), y), side);
}

// Baking F's rotation into the SH shows, without F, the colour the renderer shows with it: for
// every degree, random coefficients and deformations (rotation times stretch), along directions
// over the whole sphere.
TEST(ShRotation, BakedShShowTheColourOfTheFlowFrame) {
  std::mt19937 rng(8);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int degree = 0; degree <= 3; ++degree) {
    ParticleSet p;
    p.sh_degree = degree;
    p.resize(6);
    p.deformation.assign(p.size(), Mat3::Identity());
    for (float& c : p.sh_coefficients) c = u(rng);
    for (Mat3& f : p.deformation) {
      const Mat3 r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
      f = r * Vec3(0.7, 1.0, 1.6).asDiagonal();
    }
    const ParticleSet flow = p;
    bake_deformation_rotation_into_sh(p);
    EXPECT_TRUE(p.deformation.empty());
    const std::size_t block = 3 * std::size_t(p.sh_coefficients_per_channel());
    double max_difference = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p.sh_coefficients[i * block], flow.sh_coefficients[i * block]);  // DC untouched
      for (int s = 0; s < 50; ++s) {
        const Vec3 d = Vec3(n(rng), n(rng), n(rng)).normalized();
        const Eigen::Vector3f baked = sh_to_color(degree, &p.sh_coefficients[i * block], d);
        const Eigen::Vector3f with_flow =
            sh_to_color_with_flow(degree, &flow.sh_coefficients[i * block], flow.deformation[i], d);
        max_difference = std::max(max_difference, double((baked - with_flow).cwiseAbs().maxCoeff()));
      }
    }
    // Float coefficients of order 1 summed over 16 basis terms: a few 1e-7.
    EXPECT_LT(max_difference, 2e-6) << "degree " << degree;
  }
}

}  // namespace
}  // namespace gsph::gaussian
