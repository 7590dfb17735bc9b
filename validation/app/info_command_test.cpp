// Pins `gsph info` for .ply files: the kind is told by magic bytes before the extension, and the
// summary of the shipped donut scene states its count, SH degree, bounds and ranges.
#include "app/info_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>

#include "core/errors.h"

namespace gsph::app {
namespace {

const std::string kDonut = std::string(GSPH_SOURCE_DIR) + "/cases/scenes/gshairlod_donut_fused.ply";

std::string scratch(const std::string& name, const std::string& bytes) {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/test_output/info";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
  return dir + "/" + name;
}

TEST(InfoCommand, DetectsKindByMagicThenExtension) {
  EXPECT_EQ(detect_info_file_kind(kDonut), InfoFileKind::ply);
  EXPECT_EQ(detect_info_file_kind(scratch("named.h5", "ply\nformat ascii 1.0\n")), InfoFileKind::ply);
  EXPECT_EQ(detect_info_file_kind(scratch("archive.bin", std::string("\x89HDF\r\n\x1a\n", 8))),
            InfoFileKind::run_archive);
  EXPECT_EQ(detect_info_file_kind(scratch("broken.ply", "xyz")), InfoFileKind::ply);
  EXPECT_THROW(detect_info_file_kind(scratch("notes.txt", "hello")), InputError);
  EXPECT_THROW(detect_info_file_kind(scratch("missing_dir/none.ply", "")), InputError);
}

TEST(InfoCommand, SummarisesTheDonutScene) {
  const PlySummary s = summarize_ply(io::read_ply(kDonut));
  EXPECT_EQ(s.gaussians, 45624u);
  EXPECT_EQ(s.sh_degree, 0);
  EXPECT_FALSE(s.has_normals);
  // Source note values (gshairlod_donut_fused.SOURCE.md), half a unit of their last digit.
  EXPECT_NEAR(s.bounds_min.x(), -0.103, 0.0005);
  EXPECT_NEAR(s.bounds_max.y(), 0.110, 0.0005);
  EXPECT_NEAR(s.opacity_logit_min, -6.5, 0.05);
  EXPECT_NEAR(s.log_scale_max, -3.4, 0.05);
  // Activated ranges are the activations of the stored extremes (sigmoid and exp are monotone).
  EXPECT_DOUBLE_EQ(s.opacity_max, 1.0 / (1.0 + std::exp(-s.opacity_logit_max)));
  EXPECT_DOUBLE_EQ(s.scale_min, std::exp(s.log_scale_min));
  const std::string text = format_ply_summary(kDonut, s);
  EXPECT_NE(text.find("gaussians       45624\n"), std::string::npos) << text;
  EXPECT_NE(text.find("SH degree       0"), std::string::npos) << text;
  EXPECT_NE(text.find("opacity"), std::string::npos) << text;
}

}  // namespace
}  // namespace gsph::app
