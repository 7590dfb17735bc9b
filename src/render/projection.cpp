// EWA projection of a 3D Gaussian to the image (see projection.h for the rules and their source).
#include "render/projection.h"

#include <algorithm>

namespace gsph::render {
namespace {

// 3DGS getRect: tiles from floor((x - r)/16) to floor((x + r + 15)/16), clamped to the grid. The
// clamp happens in floating point so that far-off means cannot overflow an int; after it,
// truncation is floor (and cheaper than a call to std::floor without SSE4.1).
int tile_index(double position, int count) {
  return static_cast<int>(std::clamp(position / kTileSize, 0.0, double(count)));
}

// ceil for 0 <= value < 2^31, as above without a call.
int ceil_non_negative(double value) {
  const int truncated = static_cast<int>(value);
  return truncated + (truncated < value);
}

}  // namespace

ProjectedGaussian project_gaussian(const Camera& camera, const Vec3& position_m,
                                   const Mat3& covariance_m2, double opacity) {
  ProjectedGaussian g;
  const Mat3& rotation = camera.world_to_camera_rotation;
  const Vec3 t = rotation * position_m + camera.world_to_camera_translation;
  if (t.z() <= kNearPlaneM) return g;

  // Jacobian of the perspective map at t, with x/z and y/z clamped to 1.3 tan(fov/2) so that
  // Gaussians far outside the frustum do not get an exploding affine approximation.
  const double limit_x = kFrustumClampFactor * camera.tan_half_fov_x();
  const double limit_y = kFrustumClampFactor * camera.tan_half_fov_y();
  const double tx = std::clamp(t.x() / t.z(), -limit_x, limit_x) * t.z();
  const double ty = std::clamp(t.y() / t.z(), -limit_y, limit_y) * t.z();
  const double fx = camera.focal_x_px, fy = camera.focal_y_px;
  // J = [fx/z 0 -fx tx/z^2; 0 fy/z -fy ty/z^2]. Sigma' = J W Sigma W^T J^T (Zwicker et al. 2002,
  // EWA splatting, Eq. 31), plus the dilation; written out on rows because J has two zeros and
  // Sigma' is symmetric (Eigen's general products were most of this function's time).
  const double j00 = fx / t.z(), j02 = -fx * tx / (t.z() * t.z());
  const double j11 = fy / t.z(), j12 = -fy * ty / (t.z() * t.z());
  const Eigen::RowVector3d jw0 = j00 * rotation.row(0) + j02 * rotation.row(2);  // rows of J W
  const Eigen::RowVector3d jw1 = j11 * rotation.row(1) + j12 * rotation.row(2);
  const Eigen::RowVector3d jw0_sigma = jw0 * covariance_m2, jw1_sigma = jw1 * covariance_m2;
  const double a = jw0_sigma.dot(jw0) + kDilationPx2;  // Sigma' = [a b; b c]
  const double b = jw0_sigma.dot(jw1);
  const double c = jw1_sigma.dot(jw1) + kDilationPx2;
  const double det = a * c - b * b;
  if (!(det > 0)) return g;  // the dilation keeps det >= 0.09 for any PSD Sigma; NaN fails here
  const double mid = 0.5 * (a + c);
  const double spread = std::sqrt(std::max(0.1, mid * mid - det));  // 3DGS's floor of 0.1
  const double lambda_max = mid + spread;
  const int radius = ceil_non_negative(3.0 * std::sqrt(lambda_max));

  const double x_px = fx * t.x() / t.z() + 0.5 * (camera.width_px - 1);
  const double y_px = fy * t.y() / t.z() + 0.5 * (camera.height_px - 1);
  const TileGrid grid = tile_grid(camera);
  g.tiles.x_begin = tile_index(x_px - radius, grid.tiles_x);
  g.tiles.y_begin = tile_index(y_px - radius, grid.tiles_y);
  g.tiles.x_end = tile_index(x_px + radius + kTileSize - 1, grid.tiles_x);
  g.tiles.y_end = tile_index(y_px + radius + kTileSize - 1, grid.tiles_y);
  if (g.tiles.empty()) return g;

  g.visible = true;
  g.x_px = float(x_px);
  g.y_px = float(y_px);
  g.depth_m = float(t.z());
  g.conic_xx = float(c / det);
  g.conic_xy = float(-b / det);
  g.conic_yy = float(a / det);
  g.cov_xx = float(a);
  g.cov_yy = float(c);
  g.opacity = float(opacity);
  g.radius_px = radius;
  return g;
}

}  // namespace gsph::render
