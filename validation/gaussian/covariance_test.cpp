// Pins core/covariance.h: Sigma = R S S^T R^T from scale and (unnormalised) quaternion, and the
// canonical inverse (descending scales, det R = +1, w >= 0), round trip on random SPD matrices
// including nearly degenerate and repeated eigenvalues.
#include "core/covariance.h"

#include <gtest/gtest.h>

#include <random>

namespace gsph::gaussian {
namespace {

Eigen::Quaterniond random_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(Covariance, FromScaleAndRotation) {
  const Mat3 axis_aligned = covariance_from_scale_rotation(Vec3(1, 2, 3), Eigen::Quaterniond::Identity());
  EXPECT_EQ(axis_aligned, Mat3(Vec3(1, 4, 9).asDiagonal()));
  // 90 degrees about z, not normalised (x 5): x axis -> y axis.
  const double c = std::sqrt(0.5);
  const Mat3 turned = covariance_from_scale_rotation(Vec3(1, 2, 3), Eigen::Quaterniond(5 * c, 0, 0, 5 * c));
  EXPECT_LT((turned - Mat3(Vec3(4, 1, 9).asDiagonal())).norm(), 1e-14 * 9);  // round-off of c^2
}

TEST(Covariance, QuaternionSignDoesNotMatter) {
  std::mt19937 rng(3);
  const Eigen::Quaterniond q = random_quaternion(rng);
  const Vec3 s(0.3, 0.2, 0.1);
  EXPECT_EQ(covariance_from_scale_rotation(s, q),
            covariance_from_scale_rotation(s, Eigen::Quaterniond(-q.coeffs())));
  EXPECT_GT(canonical_quaternion(Eigen::Quaterniond(-q.coeffs())).w() *
                canonical_quaternion(q).w(), 0.0);
}

struct Spectrum {
  const char* name;
  Vec3 eigenvalues;
};

class CovarianceRoundTrip : public ::testing::TestWithParam<Spectrum> {};

TEST_P(CovarianceRoundTrip, ReproducesSigmaAndIsCanonical) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Mat3 r = q.toRotationMatrix();
    const Mat3 sigma = r * GetParam().eigenvalues.asDiagonal() * r.transpose();
    const ScaleRotation sr = scale_rotation_from_covariance(sigma);
    const Mat3 back = covariance_from_scale_rotation(sr.scale_m, sr.rotation);
    // The symmetric eigensolver is backward stable: |error| <= c n eps |Sigma| with c ~ 10,
    // n = 3 (7e-15); 1e-13 leaves margin for the reconstruction's own round-off.
    EXPECT_LT((back - sigma).norm(), 1e-13 * sigma.norm()) << trial;
    EXPECT_GE(sr.scale_m[0], sr.scale_m[1]);
    EXPECT_GE(sr.scale_m[1], sr.scale_m[2]);
    EXPECT_GE(sr.rotation.w(), 0.0);
    EXPECT_NEAR(sr.rotation.norm(), 1.0, 1e-15);  // normalised: a few ulp of 1
    EXPECT_TRUE(sr.scale_m.allFinite());
    EXPECT_GT(sr.scale_m.minCoeff(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Spectra, CovarianceRoundTrip,
    ::testing::Values(Spectrum{"distinct", Vec3(1e-4, 4e-4, 9e-4)},
                      Spectrum{"nearly_repeated", Vec3(1e-4, 1e-4 * (1 + 1e-10), 5e-4)},
                      Spectrum{"repeated", Vec3(2e-4, 2e-4, 2e-4)},
                      Spectrum{"nearly_flat", Vec3(1e-16, 1e-4, 2e-4)},
                      Spectrum{"needle", Vec3(1e-12, 1e-12 * (1 + 1e-9), 1e-2)}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Covariance, CanonicalFormIsAFixedPointForDistinctScales) {
  // Eigenvalues separated by a factor >= 1.5: eigenvectors are conditioned by the gap
  // (|dv| <= eps |Sigma| / gap ~ 1e-15), so a second decomposition repeats the first.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat3 r = random_quaternion(rng).toRotationMatrix();
    const Mat3 sigma = r * Vec3(1.0, 2.25, 5.0).asDiagonal() * r.transpose();
    const ScaleRotation first = scale_rotation_from_covariance(sigma);
    const ScaleRotation second =
        scale_rotation_from_covariance(covariance_from_scale_rotation(first.scale_m, first.rotation));
    EXPECT_LT((first.scale_m - second.scale_m).norm(), 1e-13);
    EXPECT_LT((first.rotation.coeffs() - second.rotation.coeffs()).norm(), 1e-13) << trial;
  }
}

TEST(Covariance, SingularSigmaGivesFiniteScales) {
  const Mat3 sigma = Vec3(1.0, 0.0, 0.0).asDiagonal();
  const ScaleRotation sr = scale_rotation_from_covariance(sigma);
  EXPECT_TRUE(sr.scale_m.allFinite());
  EXPECT_GT(sr.scale_m.minCoeff(), 0.0);
  EXPECT_EQ(sr.scale_m[0], 1.0);
}

TEST(Covariance, SquareRootSquaresToSigma) {
  std::mt19937 rng(9);
  const Mat3 r = random_quaternion(rng).toRotationMatrix();
  const Mat3 sigma = r * Vec3(1e-4, 4e-4, 2.5e-3).asDiagonal() * r.transpose();
  const Mat3 root = covariance_sqrt(sigma);
  EXPECT_LT((root * root - sigma).norm(), 1e-14 * sigma.norm());  // a few eps, as above
  EXPECT_LT((root - root.transpose()).norm(), 1e-15 * root.norm());  // round-off of Q D Q^T
}

}  // namespace
}  // namespace gsph::gaussian
