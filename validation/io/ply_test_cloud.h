// Test helper: a GaussianCloud of random values (fixed seed) for any SH degree, with or without
// normals, and bitwise comparison of two clouds.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "io/ply_gaussians.h"

namespace gsph::io::testing {

inline GaussianCloud random_cloud(std::size_t n, int degree, bool normals, unsigned seed) {
  GaussianCloud cloud;
  cloud.sh_degree = degree;
  cloud.has_normals = normals;
  cloud.resize(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& v : cloud.position) v = 10.0f * u(rng);
  for (float& v : cloud.normal) v = u(rng);
  for (float& v : cloud.sh_dc) v = 2.0f * u(rng);
  for (float& v : cloud.sh_rest) v = 0.5f * u(rng);
  for (float& v : cloud.opacity_logit) v = 6.0f * u(rng);
  for (float& v : cloud.log_scale) v = -5.0f + 2.0f * u(rng);
  for (float& v : cloud.rotation_wxyz) v = 2.0f * u(rng) + 0.01f;  // never all zero
  return cloud;
}

// Bitwise equality of every field (so -0.0f and 0.0f differ, as a byte-exact round trip needs).
inline void expect_bitwise_equal(const GaussianCloud& a, const GaussianCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.sh_degree, b.sh_degree);
  EXPECT_EQ(a.has_normals, b.has_normals);
  auto same = [](const std::vector<float>& x, const std::vector<float>& y, const char* name) {
    ASSERT_EQ(x.size(), y.size()) << name;
    // memcmp of an empty vector's data() (null) is undefined: compare only what is there.
    if (!x.empty()) {
      EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(float))) << name;
    }
  };
  same(a.position, b.position, "position");
  same(a.normal, b.normal, "normal");
  same(a.sh_dc, b.sh_dc, "sh_dc");
  same(a.sh_rest, b.sh_rest, "sh_rest");
  same(a.opacity_logit, b.opacity_logit, "opacity_logit");
  same(a.log_scale, b.log_scale, "log_scale");
  same(a.rotation_wxyz, b.rotation_wxyz, "rotation_wxyz");
}

}  // namespace gsph::io::testing
