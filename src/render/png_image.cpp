// PNG encoding and decoding with libpng's simplified API (png_image), written atomically.
#include "render/png_image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "io/atomic_file.h"

namespace gsph::render {

unsigned char to_8bit(float value) {
  if (!(value == value)) return 0;  // NaN: std::clamp would pass it through to lround
  return static_cast<unsigned char>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

void write_png(const std::string& path, const Image& image, bool with_alpha) {
  GSPH_CHECK(image.width_px > 0 && image.height_px > 0, "write_png: empty image");
  const int channels = with_alpha ? 4 : 3;
  const std::size_t pixel_count = std::size_t(image.width_px) * image.height_px;
  std::vector<unsigned char> pixels(pixel_count * channels);
  for (std::size_t p = 0; p < pixel_count; ++p) {
    if (!with_alpha) {
      for (int c = 0; c < 3; ++c) pixels[p * channels + c] = to_8bit(image.rgb[3 * p + c]);
      continue;
    }
    const float alpha = image.alpha[p];
    for (int c = 0; c < 3; ++c) {
      const float own = image.rgb[3 * p + c] - (1.0f - alpha) * image.background[c];
      pixels[p * channels + c] = alpha > 0.0f ? to_8bit(own / alpha) : 0;
    }
    pixels[p * channels + 3] = to_8bit(alpha);
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width_px;
  png.height = image.height_px;
  png.format = with_alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  // One encoding into a buffer of libpng's bound on the size (asking for the size first encodes twice).
  std::vector<unsigned char> encoded(PNG_IMAGE_PNG_SIZE_MAX(png));
  png_alloc_size_t size = encoded.size();
  if (!png_image_write_to_memory(&png, encoded.data(), &size, 0, pixels.data(), 0, nullptr))
    throw InputError(path + ": cannot encode PNG: " + png.message);
  io::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), size));
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(path, "", "a readable PNG file", png.message);
  png.format = PNG_FORMAT_RGBA;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr))
    throw InputError(path, "", "a readable PNG file", png.message);
  Image image;
  image.width_px = int(png.width);
  image.height_px = int(png.height);
  const std::size_t pixel_count = std::size_t(png.width) * png.height;
  image.rgb.resize(3 * pixel_count);
  image.alpha.resize(pixel_count);
  for (std::size_t p = 0; p < pixel_count; ++p) {
    for (int c = 0; c < 3; ++c) image.rgb[3 * p + c] = pixels[4 * p + c] / 255.0f;
    image.alpha[p] = pixels[4 * p + 3] / 255.0f;
  }
  return image;
}

}  // namespace gsph::render
