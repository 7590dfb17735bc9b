// Pins the reader's refusals: each malformed file (generated here, a few bytes each) gives one
// gsph::InputError that names the file and the problem, never a crash or a huge allocation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "core/errors.h"
#include "io/ply_reader.h"
#include "io/ply_writer.h"
#include "ply_test_cloud.h"

namespace gsph::io {
namespace {

// The message of the InputError that reading `bytes` (written to a file) raises, or "" if none.
std::string error_reading(const std::string& name, const std::string& bytes) {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/test_output/ply_malformed";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_ply(path);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << "the message names the file: " << message;
    return message;
  }
  return "";
}

std::string valid_binary(std::size_t n = 4) {
  return format_ply(testing::random_cloud(n, 0, false, 1), PlyFormat::binary_little_endian);
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

#define EXPECT_MENTIONS(message, text) \
  EXPECT_NE((message).find(text), std::string::npos) << "message: " << (message)

TEST(PlyMalformed, NotAPly) {
  EXPECT_MENTIONS(error_reading("not_ply.ply", "solid cube\nfacet normal 0 0 1\n"),
                  "does not start with \"ply\"");
  EXPECT_MENTIONS(error_reading("empty.ply", ""), "does not start with \"ply\"");
}

TEST(PlyMalformed, NoEndHeader) {
  EXPECT_MENTIONS(error_reading("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"),
                  "end of file before end_header");
}

TEST(PlyMalformed, TruncatedBinary) {
  const std::string ok = valid_binary();
  EXPECT_EQ(error_reading("ok.ply", ok), "");
  const std::string m = error_reading("truncated.ply", ok.substr(0, ok.size() - 7));
  EXPECT_MENTIONS(m, "element vertex");
  EXPECT_MENTIONS(m, "truncated, or the count is wrong");
}

TEST(PlyMalformed, CountDoesNotMatchFileSize) {
  // Header says 3 vertices, data holds 4: bytes left over.
  const std::string m = error_reading("count.ply", replaced(valid_binary(4), "vertex 4", "vertex 3"));
  EXPECT_MENTIONS(m, "counts do not match the file size");
  // Header says 5, data holds 4.
  EXPECT_MENTIONS(error_reading("count5.ply", replaced(valid_binary(4), "vertex 4", "vertex 5")),
                  "truncated, or the count is wrong");
}

TEST(PlyMalformed, HugeCountIsRefusedBeforeAllocating) {
  // 10^12 vertices of 56 bytes would be 56 TB: an allocation attempt would throw bad_alloc,
  // not InputError, and fail this test.
  const std::string binary = replaced(valid_binary(), "vertex 4", "vertex 1000000000000");
  EXPECT_MENTIONS(error_reading("huge.ply", binary), "1000000000000 records of 56 bytes");
  const std::string ascii = replaced(
      format_ply(testing::random_cloud(2, 0, false, 1), PlyFormat::ascii), "vertex 2",
      "vertex 1000000000000");
  EXPECT_MENTIONS(error_reading("huge_ascii.ply", ascii), "1000000000000 ascii records");
  // An element without properties has no data, whatever its count: nothing to loop over.
  const std::string small = format_ply(testing::random_cloud(2, 0, false, 1), PlyFormat::ascii);
  EXPECT_EQ(error_reading("empty_element.ply", replaced(small, "element vertex",
                                                        "element nothing 1000000000000\nelement vertex")),
            "");
  EXPECT_MENTIONS(error_reading("overflow.ply", replaced(valid_binary(), "vertex 4",
                                                         "vertex 99999999999999999999999")),
                  "a non-negative integer count");
}

TEST(PlyMalformed, MissingProperty) {
  const std::string m = error_reading(
      "missing.ply", replaced(replaced(valid_binary(), "property float rot_3\n", ""),
                              "property float opacity\n", "property float opacity_\n"));
  EXPECT_MENTIONS(m, "missing opacity, rot_3");
}

TEST(PlyMalformed, ListProperty) {
  const std::string m = error_reading(
      "list.ply", replaced(valid_binary(), "end_header",
                           "element face 0\nproperty list uchar int vertex_indices\nend_header"));
  EXPECT_MENTIONS(m, "list property \"vertex_indices\"");
}

TEST(PlyMalformed, UnsupportedType) {
  EXPECT_MENTIONS(error_reading("half.ply", replaced(valid_binary(), "property float x", "property half x")),
                  "unsupported type \"half\"");
  // A known type, but not one a Gaussian value may have.
  EXPECT_MENTIONS(error_reading("int.ply", replaced(valid_binary(), "property float y", "property int y")),
                  "property y");
}

TEST(PlyMalformed, ShCountOfNoDegree) {
  std::string bytes = valid_binary(0);
  bytes = replaced(bytes, "property float opacity", "property float f_rest_0\nproperty float f_rest_1\nproperty float opacity");
  EXPECT_MENTIONS(error_reading("rest.ply", bytes), "0, 9, 24 or 45 properties (SH degree 0-3)");
}

TEST(PlyMalformed, UnknownFormatAndKeyword) {
  EXPECT_MENTIONS(error_reading("format.ply", replaced(valid_binary(), "binary_little_endian", "binary_middle_endian")),
                  "binary_middle_endian");
  EXPECT_MENTIONS(error_reading("keyword.ply", replaced(valid_binary(), "element vertex", "elemnt vertex")),
                  "\"elemnt\"");
  EXPECT_MENTIONS(error_reading("novertex.ply", replaced(valid_binary(), "element vertex", "element point")),
                  "an element named vertex");
}

TEST(PlyMalformed, AsciiProblems) {
  const std::string ascii = format_ply(testing::random_cloud(3, 0, false, 1), PlyFormat::ascii);
  EXPECT_MENTIONS(error_reading("ascii_short.ply", ascii.substr(0, ascii.size() - 20)),
                  "end of file (truncated data");
  EXPECT_MENTIONS(error_reading("ascii_long.ply", ascii + "1 2 3\n"), "counts do not match the data");
  const std::size_t data = ascii.find("end_header\n") + 11;
  std::string word = ascii;
  word.replace(data, word.find(' ', data) - data, "1.5abc");
  const std::string m = error_reading("ascii_word.ply", word);
  EXPECT_MENTIONS(m, "vertex 0, property x");
  EXPECT_MENTIONS(m, "\"1.5abc\"");
}

TEST(PlyMalformed, NanIsDroppedNotAnError) {
  const std::string ascii = format_ply(testing::random_cloud(3, 0, false, 1), PlyFormat::ascii);
  const std::size_t data = ascii.find("end_header\n") + 11;
  std::string with_nan = ascii;
  with_nan.replace(data, with_nan.find(' ', data) - data, "nan");
  EXPECT_EQ(error_reading("nan.ply", with_nan), "");
  const PlyReadResult r = parse_ply(with_nan, "nan.ply");
  EXPECT_EQ(r.dropped_non_finite, 1u);
  EXPECT_EQ(r.cloud.size(), 2u);
}

TEST(PlyMalformed, NoUsableGaussianIsAnError) {
  // Every vertex dropped (one NaN, one zero quaternion) leaves nothing to read: refused, not an
  // empty scene.
  GaussianCloud cloud = testing::random_cloud(2, 0, false, 1);
  cloud.position[0] = std::numeric_limits<float>::quiet_NaN();
  for (int k = 0; k < 4; ++k) cloud.rotation_wxyz[4 + k] = 0;
  const std::string message =
      error_reading("no_usable.ply", format_ply(cloud, PlyFormat::binary_little_endian));
  EXPECT_MENTIONS(message, "no usable Gaussian");
  EXPECT_MENTIONS(message, "1 of 2 with NaN");
  EXPECT_MENTIONS(message, "1 with rot_0..3 = 0");
}

}  // namespace
}  // namespace gsph::io
