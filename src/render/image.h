// A rendered RGB(A) image in floating point, rows top to bottom: the rasteriser's output before it
// is quantised to 8 bits for a PNG.
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace gsph::render {

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> rgb;    // [height][width][3], display values (3DGS colours), not clamped
  std::vector<float> alpha;  // [height][width], 1 - final transmittance: coverage by Gaussians
  // The background composited into rgb (rgb = sum c alpha T + (1 - alpha) background), so that
  // the straight colour of the Gaussians alone can be recovered for an RGBA file.
  Eigen::Vector3f background = Eigen::Vector3f::Zero();

  Eigen::Vector3f pixel(int x, int y) const {
    const std::size_t k = 3 * (std::size_t(y) * width_px + x);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

}  // namespace gsph::render
