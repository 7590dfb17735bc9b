// Pins the 3DGS .ply contract: the three encodings read back bit-identically, properties are
// found by name (order free, extras ignored, normals optional), values of any float type, and
// non-finite Gaussians are dropped with a warning.
#include "io/ply_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/ply_convert.h"
#include "io/ply_writer.h"
#include "ply_test_cloud.h"

namespace gsph::io {
namespace {

using testing::expect_bitwise_equal;
using testing::random_cloud;

struct RoundTripCase {
  PlyFormat format;
  int degree;
  bool normals;
};

class PlyRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(PlyRoundTrip, ReadWriteReadIsBitIdentical) {
  const RoundTripCase c = GetParam();
  const GaussianCloud original = random_cloud(37, c.degree, c.normals, 11);
  const std::string bytes = format_ply(original, c.format);
  const PlyReadResult first = parse_ply(bytes, "first.ply");
  EXPECT_EQ(first.format, c.format);
  EXPECT_EQ(first.cloud.sh_degree, c.degree);
  EXPECT_TRUE(first.warnings.empty());
  expect_bitwise_equal(first.cloud, original);
  const std::string again = format_ply(first.cloud, c.format);
  EXPECT_EQ(again, bytes);  // the writer is a function of the values only
  expect_bitwise_equal(parse_ply(again, "second.ply").cloud, original);
}

INSTANTIATE_TEST_SUITE_P(
    AllEncodings, PlyRoundTrip,
    ::testing::Values(RoundTripCase{PlyFormat::binary_little_endian, 0, false},
                      RoundTripCase{PlyFormat::binary_little_endian, 3, true},
                      RoundTripCase{PlyFormat::binary_big_endian, 1, false},
                      RoundTripCase{PlyFormat::binary_big_endian, 3, true},
                      RoundTripCase{PlyFormat::ascii, 2, false},
                      RoundTripCase{PlyFormat::ascii, 3, true}),
    [](const auto& info) {
      const char* f = info.param.format == PlyFormat::ascii             ? "ascii"
                      : info.param.format == PlyFormat::binary_big_endian ? "big_endian"
                                                                          : "little_endian";
      return std::string(f) + "_degree" + std::to_string(info.param.degree) +
             (info.param.normals ? "_normals" : "");
    });

TEST(PlyReader, EncodingsAgree) {
  const GaussianCloud cloud = random_cloud(20, 3, false, 5);
  const GaussianCloud le = parse_ply(format_ply(cloud, PlyFormat::binary_little_endian), "le").cloud;
  const GaussianCloud be = parse_ply(format_ply(cloud, PlyFormat::binary_big_endian), "be").cloud;
  const GaussianCloud as = parse_ply(format_ply(cloud, PlyFormat::ascii), "ascii").cloud;
  expect_bitwise_equal(le, be);
  expect_bitwise_equal(le, as);
}

TEST(PlyReader, FindsPropertiesByNameAndIgnoresExtras) {
  // Shuffled order, a double, integer extras, normals absent, a second element after vertex.
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 2\n"
      "property float rot_3\nproperty uchar red\nproperty float opacity\nproperty double x\n"
      "property float y\nproperty float z\nproperty float f_dc_2\nproperty float f_dc_1\n"
      "property float f_dc_0\nproperty float scale_2\nproperty float scale_1\n"
      "property float scale_0\nproperty float rot_0\nproperty float rot_1\nproperty float rot_2\n"
      "property int flag\nelement camera 1\nproperty float fx\nend_header\n"
      "0.5 255 -1.25 1.0000000000000002 2 3 0.3 0.2 0.1 -3 -2 -1 1 0 0 7\n"
      "-0.5 0 2.5 -4 -5 -6 -0.3 -0.2 -0.1 -6 -5 -4 0 1 0 8\n"
      "1000\n";
  const PlyReadResult r = parse_ply(text, "hand.ply");
  const GaussianCloud& c = r.cloud;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.sh_degree, 0);
  EXPECT_FALSE(c.has_normals);
  EXPECT_EQ(c.position[0], 1.0f);  // the double 1 + 2^-52 rounds to the float 1
  EXPECT_EQ(c.position[4], -5.0f);
  EXPECT_EQ(c.sh_dc[0], 0.1f);
  EXPECT_EQ(c.sh_dc[2], 0.3f);
  EXPECT_EQ(c.opacity_logit[1], 2.5f);
  EXPECT_EQ(c.log_scale[0], -1.0f);
  EXPECT_EQ(c.log_scale[5], -6.0f);
  EXPECT_EQ(c.rotation_wxyz[0], 1.0f);
  EXPECT_EQ(c.rotation_wxyz[3], 0.5f);
  EXPECT_EQ(c.rotation_wxyz[7], -0.5f);
  EXPECT_EQ(r.ignored_properties, (std::vector<std::string>{"red", "flag"}));
}

TEST(PlyReader, SkipsOtherBinaryElements) {
  const GaussianCloud cloud = random_cloud(3, 1, true, 2);
  std::string bytes = format_ply(cloud, PlyFormat::binary_little_endian);
  // Insert an element of two 6-byte records before the vertex element.
  const std::size_t at = bytes.find("element vertex");
  bytes.insert(at, "element extra 2\nproperty short a\nproperty uint b\n");
  bytes.insert(bytes.find("end_header\n") + 11, std::string(12, '\x7f'));
  expect_bitwise_equal(parse_ply(bytes, "extra.ply").cloud, cloud);
}

TEST(PlyReader, DropsNonFiniteGaussiansWithAWarning) {
  GaussianCloud cloud = random_cloud(6, 1, false, 3);
  cloud.position[3 * 1 + 2] = std::nanf("");
  cloud.log_scale[3 * 4] = INFINITY;
  for (int c = 0; c < 4; ++c) cloud.rotation_wxyz[4 * 5 + c] = 0.0f;  // zero quaternion
  for (PlyFormat format : {PlyFormat::binary_little_endian, PlyFormat::ascii}) {
    const PlyReadResult r = parse_ply(format_ply(cloud, format), "nan.ply");
    EXPECT_EQ(r.vertices_in_file, 6u);
    EXPECT_EQ(r.dropped_non_finite, 2u);
    EXPECT_EQ(r.dropped_zero_rotation, 1u);
    ASSERT_EQ(r.cloud.size(), 3u);
    // The survivors are Gaussians 0, 2, 3 in order.
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t source = k == 0 ? 0 : k + 1;
      EXPECT_EQ(r.cloud.opacity_logit[k], cloud.opacity_logit[source]);
      EXPECT_EQ(r.cloud.sh_rest[9 * k + 8], cloud.sh_rest[9 * source + 8]);
    }
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[0].find("nan.ply: dropped 2 of 6 Gaussians with NaN or infinite"),
              std::string::npos);
  }
}

// 3DGS tools write opacity 1 as the logit +inf (and 0 as -inf): those are opaque and transparent
// Gaussians, not broken ones; a NaN logit still is.
TEST(PlyReader, InfiniteOpacityLogitsAreOpaqueAndTransparentGaussians) {
  GaussianCloud cloud = random_cloud(5, 3, false, 21);
  cloud.opacity_logit[1] = INFINITY;
  cloud.opacity_logit[2] = -INFINITY;
  cloud.opacity_logit[4] = std::nanf("");
  for (PlyFormat format : {PlyFormat::binary_little_endian, PlyFormat::ascii}) {
    const PlyReadResult r = parse_ply(format_ply(cloud, format), "opaque.ply");
    EXPECT_EQ(r.dropped_non_finite, 1u);
    ASSERT_EQ(r.cloud.size(), 4u);
    const ParticleSet p = to_particle_set(r.cloud);
    EXPECT_EQ(p.opacity[1], 1.0);
    EXPECT_EQ(p.opacity[2], 0.0);
    EXPECT_EQ(p.opacity[3], activate_opacity(cloud.opacity_logit[3]));
  }
}

TEST(PlyReader, ReadsWhatWritePlyWroteOnDisk) {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/test_output/ply";
  std::filesystem::create_directories(dir);
  const GaussianCloud cloud = random_cloud(50, 2, false, 9);
  write_ply(dir + "/cloud.ply", cloud);
  expect_bitwise_equal(read_ply(dir + "/cloud.ply").cloud, cloud);
  EXPECT_FALSE(std::filesystem::exists(dir + "/cloud.ply.tmp"));
}

TEST(Activation, OpacityLogitIsTheInverseSigmoid) {
  EXPECT_EQ(activate_opacity(0.0), 0.5);
  // Round-off of exp/log composition: a few ulp of 1.
  for (double o : {1e-6, 0.02, 0.4, 0.5, 0.9, 0.999999})
    EXPECT_NEAR(activate_opacity(opacity_to_logit(o)), o, 1e-15) << o;
  // Clamped to |logit| <= 30; 1 - sigmoid(30) = 9.4e-14 carries the 1.1e-16 round-off of 1.0,
  // a relative 1.2e-3 that the log turns into an absolute 1.2e-3.
  EXPECT_NEAR(opacity_to_logit(1.0), 30.0, 2e-3);
  EXPECT_TRUE(std::isfinite(opacity_to_logit(0.0)));
}

}  // namespace
}  // namespace gsph::io
