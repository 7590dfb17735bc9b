// What compositing needs of one projected Gaussian, prepared once per frame: its conic, opacity,
// colour and the exponent below which it is skipped, and for binning its depth and the tiles it can
// reach (the 3DGS tile rectangle of Kerbl et al. 2023, getRect, narrowed to its alpha >= 1/255 box).
#pragma once
#include <Eigen/Dense>
#include <cstdint>

#include "render/projection.h"

namespace gsph::render {

// The pixel-skipping fields only avoid work that would have no effect: alpha >= 1/255 needs
// power >= ln(1/(255 o)), i.e. Q = d^T conic d <= q_limit = 2 ln(255 o). With 1e-3 of margin on the
// exponent (float exp and log are good to ~1e-7 relative), pixels beyond it are skipped exactly as
// the reference skips them. The compositor visits only the pixels of the ellipse Q <= q_bound,
// d = (x_px - x, y_px - y), conic [a b; b c]: rows |dy| <= sqrt(q_bound a / det), and in row dy the
// columns x_px + (b/a) dy +- sqrt(-(det/a^2) dy^2 + q_bound/a). q_bound covers the rounding of the
// float exponent test: its error is at most gamma P with P = |a| dx^2 + |c| dy^2 + 2 |b dx dy|
// <= K Q, K = 2 (a + c)^2 / det, and gamma = 1e-6 (> 16 float roundings), so every pixel passing
// it has Q <= q_limit (1 + 2 gamma K) = q_bound (for gamma K <= 1/4; beyond that no pruning).
// The bounds themselves are widened for their own float rounding (splat.cpp).
struct Splat {
  float x_px, y_px, conic_xx, conic_xy, conic_yy, opacity;
  float skip_below;  // exponent: ln(1/(255 o)) - 1e-3; q_limit = -2 skip_below (exact in float)
  Eigen::Vector3f color;
  float reach_y_px;      // rows: sqrt(q_bound a / det), widened
  float span_slope;      // b / a
  float span_quadratic;  // -det / a^2 (< 0)
  float span_constant;   // q_bound / a
  float span_margin_px;  // added to the half width sqrt(span_quadratic dy^2 + span_constant)
};

// Tiles [x_begin, x_end) x [y_begin, y_end) a splat is binned into; empty when it contributes
// nowhere. 16-bit tile indices (images up to 1 048 560 px a side; rasterize checks).
struct SplatFootprint {
  float depth_m;  // view-space z > 0.2 m, the front-to-back sort key
  std::uint16_t x_begin, y_begin, x_end, y_end;
  bool empty() const { return x_end <= x_begin || y_end <= y_begin; }
};

struct PreparedSplat {
  Splat splat;
  SplatFootprint footprint;
};

// `g` visible (project_gaussian's result); `color` its display colour.
PreparedSplat prepare_splat(const ProjectedGaussian& g, const Eigen::Vector3f& color);

}  // namespace gsph::render
