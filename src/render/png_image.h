// 8-bit PNG output and input through libpng, for rendered frames and reference images. Values are
// clamped to [0, 1] and rounded to the nearest of 256 levels; no gamma curve is applied (3DGS
// colours are already display values).
#pragma once
#include <string>

#include "render/image.h"

namespace gsph::render {

// Writes RGB (image.rgb, background included), or RGBA with `with_alpha`: alpha = image.alpha and
// the straight (not premultiplied) colour of the Gaussians alone, (rgb - (1 - alpha) background)
// / alpha (0 where alpha = 0), as PNG defines RGBA. Atomic (temporary file + rename); InputError
// naming the path if it cannot be written.
void write_png(const std::string& path, const Image& image, bool with_alpha);

// Reads any PNG as 8-bit RGBA; rgb and alpha are level/255. InputError naming the path on failure.
Image read_png(const std::string& path);

// The 8-bit level of a display value: round(clamp(v, 0, 1) * 255).
unsigned char to_8bit(float value);

}  // namespace gsph::render
