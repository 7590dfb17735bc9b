// Per-tile front-to-back compositing (see tile_compositing.h).
#include "render/tile_compositing.h"

#include <algorithm>
#include <cmath>

namespace gsph::render {
namespace {

// First and last pixel index inside a span [low, high] (ceil(low) and floor(high) for bounds >= 0;
// below 0 the clip to the tile decides), for any float: an infinite or NaN bound gives the whole
// range. The spans already carry their rounding margins (splat.h), so the pixels just outside
// them need no visit.
int first_pixel(float low) {
  const float clamped = std::min(float(1 << 30), std::max(-1.0f, low));
  const int truncated = int(clamped);
  return truncated + (float(truncated) < clamped);
}
int last_pixel(float high) { return int(std::max(-1.0f, std::min(float(1 << 30), high))); }

}  // namespace

TileState start_tile(int tile_x, int tile_y, int width_px, int height_px) {
  TileState tile;
  tile.x0 = tile_x * kTileSize;
  tile.y0 = tile_y * kTileSize;
  tile.x1 = std::min(tile.x0 + kTileSize, width_px);
  tile.y1 = std::min(tile.y0 + kTileSize, height_px);
  tile.remaining = (tile.x1 - tile.x0) * (tile.y1 - tile.y0);
  tile.transmittance.fill(1.0f);
  tile.color_sum.fill(0.0f);
  tile.done.fill(false);
  return tile;
}

// The loop runs splat-outer, pixel-inner, which gives each pixel the same sequence of operations
// as a per-pixel loop over the same list; only pixels inside the splat's Q <= q_bound ellipse
// (splat.h) are visited, the others being skipped by the exponent test anyway.
void composite_splats(TileState& tile, std::span<const Splat> splats) {
  const int tile_w = tile.x1 - tile.x0;
  for (const Splat& g : splats) {
    if (tile.remaining == 0) return;
    const Eigen::Vector3f& c = g.color;
    const int y_last = std::min(tile.y1 - 1, last_pixel(g.y_px + g.reach_y_px));
    for (int y = std::max(tile.y0, first_pixel(g.y_px - g.reach_y_px)); y <= y_last; ++y) {
      const float dy = g.y_px - float(y);
      const float radicand = g.span_quadratic * dy * dy + g.span_constant;  // row span (splat.h)
      if (radicand < 0.0f) continue;
      const float half_width = std::sqrt(radicand) + g.span_margin_px;
      const float centre_x = g.x_px + g.span_slope * dy;
      const int xa = std::max(tile.x0, first_pixel(centre_x - half_width));
      const int xb = std::min(tile.x1 - 1, last_pixel(centre_x + half_width));
      for (int x = xa; x <= xb; ++x) {
        const int p = (y - tile.y0) * tile_w + (x - tile.x0);
        if (tile.done[p]) continue;
        // splat_alpha's rule (projection.h), written out so that the cheap exponent test comes first.
        const float dx = g.x_px - float(x);
        const float power = -0.5f * (g.conic_xx * dx * dx + g.conic_yy * dy * dy) - g.conic_xy * dx * dy;
        if (power > 0.0f || power < g.skip_below) continue;
        const float alpha = std::min(kMaxAlpha, g.opacity * std::exp(power));
        if (alpha < kMinAlpha) continue;
        const float test_t = tile.transmittance[p] * (1.0f - alpha);
        if (test_t < kMinTransmittance) {
          tile.done[p] = true;
          --tile.remaining;
          continue;
        }
        const float weight = alpha * tile.transmittance[p];
        tile.color_sum[3 * p] += c.x() * weight;
        tile.color_sum[3 * p + 1] += c.y() * weight;
        tile.color_sum[3 * p + 2] += c.z() * weight;
        tile.transmittance[p] = test_t;
      }
    }
  }
}

void finish_tile(const TileState& tile, const Eigen::Vector3f& background, Image& image) {
  const int tile_w = tile.x1 - tile.x0;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const int p = (y - tile.y0) * tile_w + (x - tile.x0);
      const std::size_t pixel = std::size_t(y) * image.width_px + x;
      for (int ch = 0; ch < 3; ++ch)
        image.rgb[3 * pixel + ch] = tile.color_sum[3 * p + ch] + tile.transmittance[p] * background[ch];
      image.alpha[pixel] = 1.0f - tile.transmittance[p];
    }
  }
}

}  // namespace gsph::render
