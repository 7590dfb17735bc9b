// Per-Gaussian compositing data and its tile footprint (see splat.h).
#include "render/splat.h"

#include <algorithm>
#include <cmath>

namespace gsph::render {
namespace {

int floor_div(int value, int divisor) {
  return value >= 0 ? value / divisor : -((divisor - 1 - value) / divisor);
}

// Narrows the tiles [begin, end) to those holding the pixels [centre - reach, centre + reach],
// conservatively rounded outwards. A reach that is not finite (a degenerate conic) narrows nothing.
void narrow_tile_span(double centre_px, double reach_px, int& begin, int& end) {
  if (!std::isfinite(reach_px)) return;
  // Clamped so that the conversions cannot overflow; truncation towards zero is floor for >= 0 and
  // one pixel to the right of it below 0, where the tile 0 lower bound wins anyway.
  constexpr double kFar = 1 << 30;
  const int first_px = int(std::clamp(centre_px - reach_px, -1.0, kFar));
  const int last_px = int(std::clamp(centre_px + reach_px, -2.0 * kTileSize, kFar)) + 1;  // >= ceil
  begin = std::clamp(floor_div(first_px, kTileSize), begin, end);
  end = std::clamp(floor_div(last_px, kTileSize) + 1, begin, end);
}

}  // namespace

PreparedSplat prepare_splat(const ProjectedGaussian& g, const Eigen::Vector3f& color) {
  PreparedSplat prepared;
  Splat& s = prepared.splat;
  s = {g.x_px, g.y_px, g.conic_xx, g.conic_xy, g.conic_yy, g.opacity, 0, color, 0, 0, -1, -1, 0};
  SplatFootprint& footprint = prepared.footprint;
  footprint = {g.depth_m, 0, 0, 0, 0};
  s.skip_below = std::log(kMinAlpha / g.opacity) - 1e-3f;
  const float q_limit = -2.0f * s.skip_below;
  if (!(q_limit > 0.0f)) return prepared;  // opacity <= 1/255: contributes nowhere

  // The ellipse's constants (splat.h) in double from the float conic: the products are exact
  // there, so det has no cancellation even for needle-like splats.
  const double a = g.conic_xx, b = g.conic_xy, c = g.conic_yy;
  const double det = a * c - b * b;
  const double rounding_bound = 1e-6 * 2 * (a + c) * (a + c) / det;  // gamma K of splat.h
  const double q_bound = rounding_bound <= 0.25 ? q_limit * (1 + 2 * rounding_bound) : HUGE_VAL;
  // Widening for the float evaluation of the bounds: dy, dx and the centre carry ~6e-8 of their
  // magnitudes, the radicand ~4 roundings of span_constant (a half width error of at most
  // sqrt(5e-7 span_constant)), and the stored constants 6e-8 relative each.
  const double reach_x = std::sqrt(q_bound * c / det) * (1 + 1e-6) + 1e-3 + 1e-6 * std::abs(g.x_px);
  const double reach_y = std::sqrt(q_bound * a / det) * (1 + 1e-6) + 1e-3 + 1e-6 * std::abs(g.y_px);
  s.reach_y_px = float(reach_y);
  s.span_slope = float(b / a);
  s.span_quadratic = float(-det / (a * a));
  s.span_constant = float(q_bound / a);
  s.span_margin_px =
      float(1e-3 + 1e-3 * std::sqrt(q_bound / a) + 1e-6 * (std::abs(g.x_px) + std::abs(b / a) * reach_y));

  // Tiles outside this box hold no pixel that passes the exponent test, so leaving them out
  // changes no pixel.
  int x_begin = g.tiles.x_begin, x_end = g.tiles.x_end, y_begin = g.tiles.y_begin, y_end = g.tiles.y_end;
  narrow_tile_span(g.x_px, reach_x, x_begin, x_end);
  narrow_tile_span(g.y_px, reach_y, y_begin, y_end);
  footprint.x_begin = std::uint16_t(x_begin);
  footprint.x_end = std::uint16_t(x_end);
  footprint.y_begin = std::uint16_t(y_begin);
  footprint.y_end = std::uint16_t(y_end);
  return prepared;
}

}  // namespace gsph::render
