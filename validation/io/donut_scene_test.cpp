// Pins the shipped real scene cases/scenes/gshairlod_donut_fused.ply against its source note
// (gshairlod_donut_fused.SOURCE.md): count, SH degree, no normals, and the value ranges stated there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "io/ply_reader.h"
#include "io/ply_writer.h"

namespace gsph::io {
namespace {

const std::string kDonut = std::string(GSPH_SOURCE_DIR) + "/cases/scenes/gshairlod_donut_fused.ply";

struct MinMax {
  double min = INFINITY, max = -INFINITY;
  void add(double v) { min = std::min(min, v); max = std::max(max, v); }
};

TEST(DonutScene, CountDegreeAndLayout) {
  const PlyReadResult r = read_ply(kDonut);
  EXPECT_EQ(r.vertices_in_file, 45624u);
  EXPECT_EQ(r.cloud.size(), 45624u);  // nothing dropped: all values finite
  EXPECT_EQ(r.cloud.sh_degree, 0);
  EXPECT_FALSE(r.cloud.has_normals);
  EXPECT_EQ(r.format, PlyFormat::binary_little_endian);
  EXPECT_TRUE(r.ignored_properties.empty());
}

TEST(DonutScene, ValueRangesOfTheSourceNote) {
  const GaussianCloud c = read_ply(kDonut).cloud;
  MinMax logit, log_scale, quaternion_norm, x, y, z;
  std::size_t above_04 = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    logit.add(c.opacity_logit[i]);
    above_04 += activate_opacity(c.opacity_logit[i]) > 0.4;
    for (int k = 0; k < 3; ++k) log_scale.add(c.log_scale[3 * i + k]);
    double q2 = 0;
    for (int k = 0; k < 4; ++k) q2 += double(c.rotation_wxyz[4 * i + k]) * c.rotation_wxyz[4 * i + k];
    quaternion_norm.add(std::sqrt(q2));
    x.add(c.position[3 * i]);
    y.add(c.position[3 * i + 1]);
    z.add(c.position[3 * i + 2]);
  }
  // The note rounds to the digits it prints: tolerance = half a unit of its last digit.
  EXPECT_NEAR(logit.min, -6.5, 0.05);
  EXPECT_NEAR(logit.max, 8.9, 0.05);
  EXPECT_NEAR(log_scale.min, -9.7, 0.05);
  EXPECT_NEAR(log_scale.max, -3.4, 0.05);
  EXPECT_NEAR(quaternion_norm.min, 0.61, 0.005);
  EXPECT_NEAR(quaternion_norm.max, 2.72, 0.005);
  EXPECT_NEAR(100.0 * above_04 / c.size(), 68.7, 0.05);
  EXPECT_NEAR(x.min, -0.103, 0.0005);
  EXPECT_NEAR(x.max, 0.105, 0.0005);
  EXPECT_NEAR(y.min, -0.098, 0.0005);
  EXPECT_NEAR(y.max, 0.110, 0.0005);
  EXPECT_NEAR(z.min, -0.009, 0.0005);
  EXPECT_NEAR(z.max, 0.086, 0.0005);
}

TEST(DonutScene, WriterReproducesTheFileByteForByte) {
  // The file uses the standard layout without normals or f_rest, which is what the writer emits.
  std::ifstream in(kDonut, std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(original.size(), 2555305u);
  EXPECT_TRUE(format_ply(parse_ply(original, kDonut).cloud, PlyFormat::binary_little_endian) == original);
}

}  // namespace
}  // namespace gsph::io
