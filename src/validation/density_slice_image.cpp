#include "validation/density_slice_image.h"

#include <algorithm>
#include <cmath>

#include "render/image.h"
#include "render/png_image.h"

namespace gsph::validation {

Vec3 density_colour(double relative_density) {
  const Vec3 low(0.15, 0.35, 1.0), rest(0.9, 0.9, 0.9), high(1.0, 0.15, 0.1);
  const double t = std::clamp(relative_density, 0.0, 2.0);
  return t <= 1 ? Vec3(low + t * (rest - low)) : Vec3(rest + (t - 1) * (high - rest));
}

std::size_t write_density_slice(const std::string& path, std::span<const Vec3> positions_m,
                                std::span<const double> relative_density, double particle_radius_m,
                                const SliceView& view) {
  const int bar_px = std::max(8, view.size_px / 32);
  render::Image image;
  image.width_px = view.size_px;
  image.height_px = view.size_px + bar_px;
  image.rgb.assign(std::size_t(image.width_px) * image.height_px * 3, 0.08f);
  image.alpha.assign(std::size_t(image.width_px) * image.height_px, 1.0f);
  const int u_axis = (view.normal_axis + 1) % 3, v_axis = (view.normal_axis + 2) % 3;
  const double px_per_m = view.size_px / (2 * view.half_width_m);
  const double radius_px = std::max(1.0, particle_radius_m * px_per_m);
  auto put = [&](int x, int y, const Vec3& c) {
    const std::size_t k = 3 * (std::size_t(y) * image.width_px + x);
    for (int d = 0; d < 3; ++d) image.rgb[k + d] = float(c[d]);
  };
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    const Vec3 d = positions_m[i] - view.centre_m;
    if (std::abs(d[view.normal_axis]) > view.half_thickness_m) continue;
    ++drawn;
    const double cx = (d[u_axis] + view.half_width_m) * px_per_m;
    const double cy = (view.half_width_m - d[v_axis]) * px_per_m;  // v up
    const Vec3 colour = density_colour(relative_density[i]);
    for (int y = int(std::floor(cy - radius_px)); y <= int(std::ceil(cy + radius_px)); ++y)
      for (int x = int(std::floor(cx - radius_px)); x <= int(std::ceil(cx + radius_px)); ++x) {
        if (x < 0 || y < 0 || x >= view.size_px || y >= view.size_px) continue;
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius_px) put(x, y, colour);
      }
  }
  for (int x = 0; x < image.width_px; ++x) {
    const Vec3 colour = density_colour(2.0 * (x + 0.5) / image.width_px);
    for (int y = view.size_px + 2; y < image.height_px; ++y) put(x, y, colour);
  }
  render::write_png(path, image, false);
  return drawn;
}

}  // namespace gsph::validation
