// One Gaussian seen by a camera, as the 3DGS reference rasteriser's preprocessing computes it
// (Kerbl et al. 2023, forward.cu preprocessCUDA/computeCov2D): near culling, projected mean, EWA 2D
// covariance with the 1.3 tan(fov/2) clamp and 0.3 px^2 dilation, conic, radius and tile rectangle.
#pragma once
#include <cmath>

#include "core/types.h"
#include "render/camera.h"

namespace gsph::render {

inline constexpr int kTileSize = 16;            // 3DGS BLOCK_X = BLOCK_Y = 16
inline constexpr double kNearPlaneM = 0.2;      // 3DGS in_frustum: culled if view depth <= 0.2
inline constexpr double kFrustumClampFactor = 1.3;  // computeCov2D: x/z, y/z limited to 1.3 tan
inline constexpr double kDilationPx2 = 0.3;     // low-pass filter added to the 2D covariance
inline constexpr float kMaxAlpha = 0.99f;       // 3DGS paper, appendix: avoids numerical trouble
inline constexpr float kMinAlpha = 1.0f / 255.0f;  // contributions below one 8-bit step skipped
inline constexpr float kMinTransmittance = 1e-4f;  // stop before T would fall below this

// Tiles [x_begin, x_end) x [y_begin, y_end) of the 16x16 grid.
struct TileRect {
  int x_begin = 0, y_begin = 0, x_end = 0, y_end = 0;
  bool empty() const { return x_end <= x_begin || y_end <= y_begin; }
  bool contains(int tile_x, int tile_y) const {
    return tile_x >= x_begin && tile_x < x_end && tile_y >= y_begin && tile_y < y_end;
  }
};

struct TileGrid {
  int tiles_x = 0, tiles_y = 0;
};
inline TileGrid tile_grid(const Camera& camera) {
  return {(camera.width_px + kTileSize - 1) / kTileSize, (camera.height_px + kTileSize - 1) / kTileSize};
}

// Image-space Gaussian. Pixel-index coordinates: pixel (i, j) is evaluated at (i, j), so the mean
// is project_to_image(...) - (0.5, 0.5) (3DGS's ndc2Pix). visible = false means culled (behind the
// near plane, degenerate, or touching no tile); then the other fields are unspecified.
struct ProjectedGaussian {
  bool visible = false;
  float x_px = 0, y_px = 0;
  float depth_m = 0;                         // view-space z, the front-to-back sort key
  float conic_xx = 0, conic_xy = 0, conic_yy = 0;  // inverse of the dilated 2D covariance, 1/px^2
  float cov_xx = 0, cov_yy = 0;              // dilated 2D covariance diagonal, px^2
  float opacity = 0;
  int radius_px = 0;                         // ceil(3 sqrt(larger eigenvalue))
  TileRect tiles;
};

// `covariance_m2` is the world-space Sigma (symmetric positive semi-definite); `opacity` activated.
// Computed in double and stored as float (3DGS works in float throughout; the rules are the same).
ProjectedGaussian project_gaussian(const Camera& camera, const Vec3& position_m,
                                   const Mat3& covariance_m2, double opacity);

// The alpha of Gaussian g at pixel (px, py) by 3DGS's per-pixel rule: min(0.99, o exp(power)),
// power = -1/2 d^T conic d; 0 when power > 0 or alpha < 1/255 (the contribution is skipped).
inline float splat_alpha(const ProjectedGaussian& g, float px, float py) {
  const float dx = g.x_px - px;
  const float dy = g.y_px - py;
  const float power = -0.5f * (g.conic_xx * dx * dx + g.conic_yy * dy * dy) - g.conic_xy * dx * dy;
  if (power > 0.0f) return 0.0f;
  const float alpha = std::min(kMaxAlpha, g.opacity * std::exp(power));
  return alpha < kMinAlpha ? 0.0f : alpha;
}

}  // namespace gsph::render
