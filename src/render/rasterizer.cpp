// Tile binning, per-tile depth sort and front-to-back compositing (see rasterizer.h).
#include "render/rasterizer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numeric>

#include "core/errors.h"
#include "gaussian/sh_rotation.h"
#include "gaussian/spherical_harmonics.h"
#include "render/projection.h"

namespace gsph::render {
namespace {

constexpr int kTilePixels = kTileSize * kTileSize;

// What compositing needs of one visible Gaussian, prepared once per frame. The pixel-skipping
// fields only avoid work that would have no effect: alpha >= 1/255 needs power >= ln(1/(255 o)),
// i.e. Q = d^T conic d <= 2 ln(255 o). With 1e-3 of margin on the exponent (float exp and log
// are good to ~1e-7 relative), pixels beyond it are skipped exactly as the reference skips them.
struct Splat {
  float x_px, y_px, conic_xx, conic_xy, conic_yy, opacity;
  float skip_below;  // exponent: ln(1/(255 o)) - 1e-3
  float q_limit;     // -2 skip_below: the ellipse Q <= q_limit holds every pixel that can contribute
  int y_min, y_max;  // rows the ellipse reaches (+1 px for the rounding of this bound)
  Eigen::Vector3f color;
};

Splat make_splat(const ProjectedGaussian& g, const Eigen::Vector3f& color) {
  Splat s{g.x_px, g.y_px, g.conic_xx, g.conic_xy, g.conic_yy, g.opacity, 0, 0, 0, -1, color};
  s.skip_below = std::log(kMinAlpha / g.opacity) - 1e-3f;
  s.q_limit = -2.0f * s.skip_below;
  if (!(s.q_limit > 0.0f)) return s;  // opacity <= 1/255: contributes nowhere
  // Rows with a solution of Q <= q_limit: dy^2 <= q_limit * a / (a c - b^2) (the ellipse's extent).
  const float det = g.conic_xx * g.conic_yy - g.conic_xy * g.conic_xy;
  const float reach_y = std::sqrt(s.q_limit * g.conic_xx / det) + 1.0f;
  s.y_min = int(std::max(-1.0f, std::floor(g.y_px - reach_y)));
  s.y_max = int(std::min(float(1 << 30), std::ceil(g.y_px + reach_y)));
  return s;
}

struct TileLists {
  std::vector<std::size_t> begin;  // [n_tiles + 1] offsets into entries
  std::vector<Index> entries;      // Gaussian indices, per tile sorted by (depth, index)
};

// Sort key: view depth (> 0.2, so its IEEE bit pattern orders like the value) in the high word,
// Gaussian index in the low word. Ties in depth keep index order, as the reference's stable radix
// sort over keys emitted in index order.
std::uint64_t depth_index_key(float depth_m, Index i) {
  return (std::uint64_t(std::bit_cast<std::uint32_t>(depth_m)) << 32) | i;
}

// Bins every visible Gaussian into the tiles of its rectangle, then sorts each tile front to back.
TileLists bin_and_sort(const std::vector<ProjectedGaussian>& projected, const TileGrid& grid) {
  const std::size_t n_tiles = std::size_t(grid.tiles_x) * grid.tiles_y;
  TileLists lists;
  lists.begin.assign(n_tiles + 1, 0);
  for (const ProjectedGaussian& g : projected) {
    if (!g.visible) continue;
    for (int ty = g.tiles.y_begin; ty < g.tiles.y_end; ++ty)
      for (int tx = g.tiles.x_begin; tx < g.tiles.x_end; ++tx) ++lists.begin[ty * grid.tiles_x + tx + 1];
  }
  std::partial_sum(lists.begin.begin(), lists.begin.end(), lists.begin.begin());
  std::vector<std::uint64_t> keys(lists.begin.back());
  std::vector<std::size_t> cursor(lists.begin.begin(), lists.begin.end() - 1);
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const ProjectedGaussian& g = projected[i];
    if (!g.visible) continue;
    const std::uint64_t key = depth_index_key(g.depth_m, Index(i));
    for (int ty = g.tiles.y_begin; ty < g.tiles.y_end; ++ty)
      for (int tx = g.tiles.x_begin; tx < g.tiles.x_end; ++tx) keys[cursor[ty * grid.tiles_x + tx]++] = key;
  }
  lists.entries.resize(keys.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t tile = 0; tile < std::ptrdiff_t(n_tiles); ++tile) {
    std::sort(keys.begin() + lists.begin[tile], keys.begin() + lists.begin[tile + 1]);
    for (std::size_t k = lists.begin[tile]; k < lists.begin[tile + 1]; ++k)
      lists.entries[k] = Index(keys[k] & 0xffffffffu);
  }
  return lists;
}

// Composites one tile: for each pixel, Gaussians in list order; alpha by splat_alpha, stop before
// T would drop below 1e-4, C += c alpha T; then C + T background. The loop runs Gaussian-outer,
// pixel-inner, which gives each pixel the same sequence of operations as a per-pixel loop.
void composite_tile(int tile_x, int tile_y, const std::vector<Splat>& splats, std::span<const Index> list,
                    const Eigen::Vector3f& background, Image& image) {
  const int x0 = tile_x * kTileSize, y0 = tile_y * kTileSize;
  const int x1 = std::min(x0 + kTileSize, image.width_px), y1 = std::min(y0 + kTileSize, image.height_px);
  const int tile_w = x1 - x0;
  std::array<float, kTilePixels> transmittance;
  std::array<float, 3 * kTilePixels> color_sum{};
  std::array<bool, kTilePixels> done{};
  transmittance.fill(1.0f);
  int remaining = tile_w * (y1 - y0);
  for (const Index i : list) {
    if (remaining == 0) break;
    const Splat& g = splats[i];
    const Eigen::Vector3f& c = g.color;
    for (int y = std::max(y0, g.y_min); y <= std::min(y1 - 1, g.y_max); ++y) {
      const float dy = g.y_px - float(y);
      // Columns of this row inside Q <= q_limit: a dx^2 + 2 b dy dx + (c dy^2 - q_limit) <= 0,
      // widened by 1 px for rounding; dx = x_px - x.
      const float discriminant =
          g.conic_xy * g.conic_xy * dy * dy - g.conic_xx * (g.conic_yy * dy * dy - g.q_limit);
      if (discriminant < 0.0f) continue;
      const float half_width = std::sqrt(discriminant) / g.conic_xx + 1.0f;
      const float centre_x = g.x_px + g.conic_xy * dy / g.conic_xx;
      const int xa = std::max(x0, int(std::max(-1.0f, std::floor(centre_x - half_width))));
      const int xb = std::min(x1 - 1, int(std::min(float(1 << 30), std::ceil(centre_x + half_width))));
      for (int x = xa; x <= xb; ++x) {
        const int p = (y - y0) * tile_w + (x - x0);
        if (done[p]) continue;
        // splat_alpha's rule, written out so that the cheap exponent test comes first.
        const float dx = g.x_px - float(x);
        const float power = -0.5f * (g.conic_xx * dx * dx + g.conic_yy * dy * dy) - g.conic_xy * dx * dy;
        if (power > 0.0f || power < g.skip_below) continue;
        const float alpha = std::min(kMaxAlpha, g.opacity * std::exp(power));
        if (alpha < kMinAlpha) continue;
        const float test_t = transmittance[p] * (1.0f - alpha);
        if (test_t < kMinTransmittance) {
          done[p] = true;
          --remaining;
          continue;
        }
        const float weight = alpha * transmittance[p];
        color_sum[3 * p] += c.x() * weight;
        color_sum[3 * p + 1] += c.y() * weight;
        color_sum[3 * p + 2] += c.z() * weight;
        transmittance[p] = test_t;
      }
    }
  }
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const int p = (y - y0) * tile_w + (x - x0);
      const std::size_t pixel = std::size_t(y) * image.width_px + x;
      for (int ch = 0; ch < 3; ++ch)
        image.rgb[3 * pixel + ch] = color_sum[3 * p + ch] + transmittance[p] * background[ch];
      image.alpha[pixel] = 1.0f - transmittance[p];
    }
  }
}

}  // namespace

std::vector<Eigen::Vector3f> view_dependent_colors(const ParticleSet& particles, const Camera& camera,
                                                   const ColorCorrectionSettings& correction) {
  const std::size_t n = particles.size();
  const int degree = particles.sh_degree;
  const std::size_t stride = 3 * std::size_t(particles.sh_coefficients_per_channel());
  GSPH_CHECK(particles.sh_coefficients.size() == n * stride,
             "sh_coefficients must hold [n][(sh_degree+1)^2][3] floats");
  const Vec3 eye = camera.position_m();
  // Degree 0 has no direction to turn; the SVD per Gaussian is paid only when there are lobes.
  const bool rotate_with_flow = degree > 0 && particles.deformation.size() == n && n > 0;
  std::vector<Eigen::Vector3f> colors(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i) {
    const Vec3 direction = (particles.position_m[i] - eye).normalized();
    const float* coeffs = particles.sh_coefficients.data() + i * stride;
    const Eigen::Vector3f raw =
        rotate_with_flow ? gaussian::sh_to_color_with_flow(degree, coeffs, particles.deformation[i], direction)
                         : gaussian::sh_to_color(degree, coeffs, Eigen::Vector3f(direction.cast<float>()));
    colors[i] = correct_color(raw, correction);
  }
  return colors;
}

Image rasterize(const ParticleSet& particles, const Camera& camera, const RasterizeSettings& settings,
                std::span<const Eigen::Vector3f> precomputed_colors) {
  const std::size_t n = particles.size();
  GSPH_CHECK(camera.width_px > 0 && camera.height_px > 0, "camera image size must be positive");
  GSPH_CHECK(precomputed_colors.empty() || precomputed_colors.size() == n,
             "precomputed_colors must be empty or hold one colour per particle");
  std::vector<ProjectedGaussian> projected(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i)
    projected[i] = project_gaussian(camera, particles.position_m[i], particles.covariance_m2[i],
                                    particles.opacity[i]);
  const std::vector<Eigen::Vector3f> colors =
      precomputed_colors.empty()
          ? view_dependent_colors(particles, camera, settings.color_correction)
          : std::vector<Eigen::Vector3f>(precomputed_colors.begin(), precomputed_colors.end());

  std::vector<Splat> splats(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i)
    if (projected[i].visible) splats[i] = make_splat(projected[i], colors[i]);

  const TileGrid grid = tile_grid(camera);
  const TileLists lists = bin_and_sort(projected, grid);
  Image image;
  image.width_px = camera.width_px;
  image.height_px = camera.height_px;
  image.background = settings.background;
  image.rgb.resize(3 * std::size_t(image.width_px) * image.height_px);
  image.alpha.resize(std::size_t(image.width_px) * image.height_px);
  const std::ptrdiff_t n_tiles = std::ptrdiff_t(grid.tiles_x) * grid.tiles_y;
  // Dynamic scheduling balances uneven tiles; it does not affect the result, because every tile is
  // composited by one thread with no shared accumulation.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t tile = 0; tile < n_tiles; ++tile) {
    const std::span<const Index> list(lists.entries.data() + lists.begin[tile],
                                      lists.begin[tile + 1] - lists.begin[tile]);
    composite_tile(int(tile % grid.tiles_x), int(tile / grid.tiles_x), splats, list, settings.background,
                   image);
  }
  return image;
}

}  // namespace gsph::render
