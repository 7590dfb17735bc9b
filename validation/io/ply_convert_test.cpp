// Pins the conversion between the stored 3DGS view and the particle set: activations, the
// f_rest channel-major -> coefficient-major reorder (DC first), and the particle -> file -> particle
// round trip within float rounding.
#include "io/ply_convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/covariance.h"
#include "io/ply_reader.h"
#include "io/ply_writer.h"
#include "ply_test_cloud.h"

namespace gsph::io {
namespace {

TEST(PlyConvert, ShRestChannelMajorBecomesCoefficientMajor) {
  // f_rest_m = 1000 + m and f_dc_c = 100 + c make every source slot recognisable.
  for (int degree = 0; degree <= 3; ++degree) {
    GaussianCloud cloud = testing::random_cloud(2, degree, false, 4);
    const int rest = cloud.rest_per_gaussian();
    for (int i = 0; i < 2; ++i) {
      for (int c = 0; c < 3; ++c) cloud.sh_dc[3 * i + c] = 100.0f * (i + 1) + c;
      for (int m = 0; m < rest; ++m) cloud.sh_rest[rest * i + m] = 1000.0f * (i + 1) + m;
    }
    const ParticleSet p = to_particle_set(cloud);
    const int k_count = (degree + 1) * (degree + 1);
    ASSERT_EQ(p.sh_degree, degree);
    ASSERT_EQ(p.sh_coefficients.size(), 2u * k_count * 3);
    auto sh = [&](int i, int k, int c) { return p.sh_coefficients[(i * k_count + k) * 3 + c]; };
    for (int i = 0; i < 2; ++i)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(sh(i, 0, c), 100.0f * (i + 1) + c);  // DC first
        for (int k = 1; k < k_count; ++k)  // R of coefficients 1..K-1, then G, then B
          EXPECT_EQ(sh(i, k, c), 1000.0f * (i + 1) + c * (k_count - 1) + (k - 1));
      }
    if (degree == 3) {  // the 3DGS names spelled out: coefficient 1 of G is f_rest_15
      EXPECT_EQ(sh(0, 1, 0), 1000.0f + 0);
      EXPECT_EQ(sh(0, 1, 1), 1000.0f + 15);
      EXPECT_EQ(sh(0, 1, 2), 1000.0f + 30);
      EXPECT_EQ(sh(0, 15, 2), 1000.0f + 44);
    }
    const GaussianCloud back = to_gaussian_cloud(p);  // and back to channel-major
    EXPECT_EQ(back.sh_dc, cloud.sh_dc);
    EXPECT_EQ(back.sh_rest, cloud.sh_rest);
  }
}

TEST(PlyConvert, ActivatesOpacityScaleAndRotation) {
  GaussianCloud cloud = testing::random_cloud(1, 0, false, 1);
  cloud.opacity_logit[0] = 0.0f;
  cloud.log_scale = {std::log(0.5f), 0.0f, std::log(2.0f)};
  // rot = 3 * (cos 45deg, 0, 0, sin 45deg): a 90-degree turn about z, not normalised.
  const float c = 3.0f * std::sqrt(0.5f);
  cloud.rotation_wxyz = {c, 0.0f, 0.0f, c};
  const ParticleSet p = to_particle_set(cloud);
  EXPECT_EQ(p.opacity[0], 0.5);
  // The x axis (scale 0.5) turns onto y: Sigma = diag(1, 0.25, 4). Float inputs: log(0.5f)
  // and sqrt(0.5f) carry 6e-8 relative rounding, so entries agree to 1e-6.
  const Mat3 expected = Vec3(1.0, 0.25, 4.0).asDiagonal();
  EXPECT_LT((p.covariance_m2[0] - expected).norm(), 1e-6 * expected.norm());
}

TEST(PlyConvert, ParticleFileParticleRoundTripWithinFloatRounding) {
  const GaussianCloud cloud = testing::random_cloud(200, 1, false, 8);
  const ParticleSet p = to_particle_set(cloud);
  const ParticleSet back = to_particle_set(to_gaussian_cloud(p));
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Bound: float rounding of log s (|log s| <= 7: 7 * 6e-8 = 4.2e-7 relative in s, twice that
    // in Sigma) and of the quaternion (6e-8 per component, a rotation error of ~2e-7 times the
    // anisotropy exp(4) of this cloud's scales): 2e-5 relative covers both with margin.
    EXPECT_LT((back.covariance_m2[i] - p.covariance_m2[i]).norm(), 2e-5 * p.covariance_m2[i].norm()) << i;
    EXPECT_NEAR(back.opacity[i], p.opacity[i], 1e-7);  // float logit: 6e-8 * |logit| <= 6 * 6e-8 * 1/4
    EXPECT_EQ(back.position_m[i], p.position_m[i]);    // float -> double -> float is exact
  }
  EXPECT_EQ(back.sh_coefficients, p.sh_coefficients);
}

TEST(PlyConvert, WritesASimulatedFrame) {
  ParticleSet p;
  p.sh_degree = 1;
  p.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    p.position_m[i] = Vec3(0.125 * i, -0.5, 2.0);
    p.covariance_m2[i] = covariance_from_scale_rotation(
        Vec3(0.01, 0.02, 0.03 + 0.01 * i), Eigen::Quaterniond(1, 0.1 * i, 0.2, 0.3));
    p.opacity[i] = 0.25 * (i + 1);
    for (int k = 0; k < 12; ++k) p.sh_coefficients[12 * i + k] = 0.125f * k - 0.5f * i;
  }
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/test_output/ply";
  std::filesystem::create_directories(dir);
  write_particles_ply(dir + "/frame.ply", p);
  const PlyReadResult r = read_ply(dir + "/frame.ply");
  ASSERT_EQ(r.cloud.size(), 3u);
  EXPECT_EQ(r.cloud.sh_degree, 1);
  const ParticleSet back = to_particle_set(r.cloud);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.position_m[i], p.position_m[i]);  // binary fractions, exact in float
    // Float rounding of log-scales (|log s| < 5) and quaternion: 1e-5 relative (as above).
    EXPECT_LT((back.covariance_m2[i] - p.covariance_m2[i]).norm(), 1e-5 * p.covariance_m2[i].norm());
    EXPECT_NEAR(back.opacity[i], p.opacity[i], 1e-7);
  }
  EXPECT_EQ(back.sh_coefficients, p.sh_coefficients);
}

}  // namespace
}  // namespace gsph::io
