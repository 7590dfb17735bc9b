// Front-to-back alpha compositing of one 16x16 tile, the per-pixel loop of the 3DGS reference's
// renderCUDA (Kerbl et al. 2023): alpha = min(0.99, o exp(power)), skipped below 1/255; stop before
// T would drop below 1e-4; C += c alpha T; finally C + T background. Fed in batches, so that the
// caller can stop gathering splats once every pixel of the tile is done.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <span>

#include "render/image.h"
#include "render/projection.h"
#include "render/splat.h"

namespace gsph::render {

inline constexpr int kTilePixels = kTileSize * kTileSize;

struct TileState {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) x [y0, y1), clipped to the image
  int remaining = 0;                   // pixels still accepting contributions
  std::array<float, kTilePixels> transmittance;
  std::array<float, 3 * kTilePixels> color_sum;
  std::array<bool, kTilePixels> done;
};

TileState start_tile(int tile_x, int tile_y, int width_px, int height_px);

// Composites `splats`, which continue the tile's front-to-back order, into `tile`.
void composite_splats(TileState& tile, std::span<const Splat> splats);

// Writes C + T background and alpha = 1 - T of the tile's pixels.
void finish_tile(const TileState& tile, const Eigen::Vector3f& background, Image& image);

}  // namespace gsph::render
