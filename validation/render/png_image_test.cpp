// Pins render/png_image.h: a written PNG reads back as the 8-bit rounding of the image (RGB), or
// of the straight colour without the background plus alpha (RGBA); a missing file is an InputError.
#include "render/png_image.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace gsph::render {
namespace {

TEST(PngImage, RoundTripIsEightBitRounding) {
  Image image;
  image.width_px = 7;
  image.height_px = 5;
  image.background = Eigen::Vector3f(0.2f, 0.5f, 1.0f);
  for (int k = 0; k < 35; ++k) {
    image.alpha.push_back(k / 34.0f);
    for (int c = 0; c < 3; ++c) image.rgb.push_back(-0.2f + 1.4f * ((k * 3 + c) % 17) / 16.0f);
  }
  for (bool with_alpha : {false, true}) {
    const std::string path = std::string(GSPH_BINARY_DIR) + "/png_round_trip.png";
    write_png(path, image, with_alpha);
    const Image back = read_png(path);
    ASSERT_EQ(back.width_px, 7);
    ASSERT_EQ(back.height_px, 5);
    for (int k = 0; k < 35; ++k) {
      for (int c = 0; c < 3; ++c) {
        const float a = image.alpha[k];
        const float expected = with_alpha ? (a > 0 ? (image.rgb[3 * k + c] - (1 - a) * image.background[c]) / a : 0.0f)
                                          : image.rgb[3 * k + c];
        EXPECT_EQ(back.rgb[3 * k + c], to_8bit(expected) / 255.0f);
      }
      EXPECT_EQ(back.alpha[k], with_alpha ? to_8bit(image.alpha[k]) / 255.0f : 1.0f);
    }
  }
  EXPECT_EQ(to_8bit(-1.0f), 0);
  EXPECT_EQ(to_8bit(2.0f), 255);
  EXPECT_EQ(to_8bit(0.5f), 128);  // 127.5 rounds half away from zero
}

TEST(PngImage, MissingFileIsInputError) {
  EXPECT_THROW(read_png(std::string(GSPH_BINARY_DIR) + "/no_such_image.png"), InputError);
}

}  // namespace
}  // namespace gsph::render
