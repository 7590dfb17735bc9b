// Orchestration of the tile rasteriser (see rasterizer.h): per-Gaussian preparation, binning,
// then per tile a front-to-back sort, a gather of its splats and compositing.
#include "render/rasterizer.h"

#include <algorithm>
#include <cstdint>

#include "core/errors.h"
#include "gaussian/sh_rotation.h"
#include "gaussian/spherical_harmonics.h"
#include "render/projection.h"
#include "render/scratch_array.h"
#include "render/splat.h"
#include "render/tile_bins.h"
#include "render/tile_compositing.h"

namespace gsph::render {
namespace {

// What every Gaussian's colour needs of the frame; view_dependent_color evaluates one.
struct ColorContext {
  const ParticleSet& particles;
  Vec3 eye;
  std::size_t stride;     // floats per Gaussian in sh_coefficients
  bool rotate_with_flow;  // particles carry their deformation F
  const ColorCorrectionSettings& correction;
};

// Checks the SH layout only when `evaluates_sh`: precomputed colours need no coefficients.
ColorContext color_context(const ParticleSet& particles, const Camera& camera,
                           const ColorCorrectionSettings& correction, bool evaluates_sh) {
  const std::size_t n = particles.size();
  const std::size_t stride = 3 * std::size_t(particles.sh_coefficients_per_channel());
  GSPH_CHECK(!evaluates_sh || particles.sh_coefficients.size() == n * stride,
             "sh_coefficients must hold [n][(sh_degree+1)^2][3] floats");
  // Degree 0 has no direction to turn; the SVD per Gaussian is paid only when there are lobes.
  const bool rotate_with_flow = particles.sh_degree > 0 && particles.deformation.size() == n && n > 0;
  return {particles, camera.position_m(), stride, rotate_with_flow, correction};
}

Eigen::Vector3f view_dependent_color(const ColorContext& context, std::size_t i) {
  const ParticleSet& particles = context.particles;
  const int degree = particles.sh_degree;
  const Vec3 direction = (particles.position_m[i] - context.eye).normalized();
  const float* coeffs = particles.sh_coefficients.data() + i * context.stride;
  const Eigen::Vector3f raw =
      context.rotate_with_flow
          ? gaussian::sh_to_color_with_flow(degree, coeffs, particles.deformation[i], direction)
          : gaussian::sh_to_color(degree, coeffs, Eigen::Vector3f(direction.cast<float>()));
  return correct_color(raw, context.correction);
}

// Splats are gathered into tile order in batches of this many, so that a tile whose pixels are all
// done stops gathering; the batch (15 kB) stays in L1/L2 while it is composited.
constexpr std::size_t kGatherBatch = 256;
constexpr std::size_t kPrefetchAhead = 16;

}  // namespace

std::vector<Eigen::Vector3f> view_dependent_colors(const ParticleSet& particles, const Camera& camera,
                                                   const ColorCorrectionSettings& correction) {
  const ColorContext context = color_context(particles, camera, correction, true);
  std::vector<Eigen::Vector3f> colors(particles.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(particles.size()); ++i)
    colors[i] = view_dependent_color(context, i);
  return colors;
}

Image rasterize(const ParticleSet& particles, const Camera& camera, const RasterizeSettings& settings,
                std::span<const Eigen::Vector3f> precomputed_colors) {
  const std::size_t n = particles.size();
  GSPH_CHECK(camera.width_px > 0 && camera.height_px > 0, "camera image size must be positive");
  GSPH_CHECK(precomputed_colors.empty() || precomputed_colors.size() == n,
             "precomputed_colors must be empty or hold one colour per particle");
  const TileGrid grid = tile_grid(camera);
  GSPH_CHECK(grid.tiles_x <= 0xffff && grid.tiles_y <= 0xffff, "image too large for 16-bit tile indices");
  const ColorContext context =
      color_context(particles, camera, settings.color_correction, precomputed_colors.empty());

  // Not zeroed on purpose: splats[i] is written (and read) only where footprints[i] is not empty,
  // and zeroing ~70 MB per frame at 1M Gaussians would cost more than the projection.
  ScratchArray<Splat> splats(n);
  ScratchArray<SplatFootprint> footprints(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < std::ptrdiff_t(n); ++i) {
    const ProjectedGaussian g =
        project_gaussian(camera, particles.position_m[i], particles.covariance_m2[i], particles.opacity[i]);
    if (!g.visible) {
      footprints[i] = {};
      continue;
    }
    const Eigen::Vector3f color =
        precomputed_colors.empty() ? view_dependent_color(context, i) : precomputed_colors[i];
    const PreparedSplat prepared = prepare_splat(g, color);
    splats[i] = prepared.splat;
    footprints[i] = prepared.footprint;
  }

  TileBins bins = bin_into_tiles(footprints.span(), grid);
  Image image;
  image.width_px = camera.width_px;
  image.height_px = camera.height_px;
  image.background = settings.background;
  image.rgb.resize(3 * std::size_t(image.width_px) * image.height_px);
  image.alpha.resize(std::size_t(image.width_px) * image.height_px);
  const std::ptrdiff_t n_tiles = std::ptrdiff_t(grid.tiles_x) * grid.tiles_y;
#pragma omp parallel
  {
    std::vector<Splat> batch(kGatherBatch);
    std::vector<std::uint64_t> sort_scratch;
    // Dynamic scheduling balances uneven tiles; it does not affect the result, because every tile
    // is composited by one thread with no shared accumulation.
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t t = 0; t < n_tiles; ++t) {
      const std::span<std::uint64_t> keys(bins.keys.data() + bins.begin[t],
                                          bins.begin[t + 1] - bins.begin[t]);
      sort_tile_front_to_back(keys, sort_scratch);
      TileState tile =
          start_tile(int(t % grid.tiles_x), int(t / grid.tiles_x), image.width_px, image.height_px);
      for (std::size_t first = 0; first < keys.size() && tile.remaining > 0; first += kGatherBatch) {
        const std::size_t count = std::min(kGatherBatch, keys.size() - first);
        for (std::size_t k = 0; k < count; ++k) {
          // The splats of a tile lie scattered over the array: ask for them a few entries ahead.
          if (first + k + kPrefetchAhead < keys.size())
            __builtin_prefetch(&splats[key_gaussian_index(keys[first + k + kPrefetchAhead])]);
          batch[k] = splats[key_gaussian_index(keys[first + k])];
        }
        composite_splats(tile, {batch.data(), count});
      }
      finish_tile(tile, settings.background, image);
    }
  }
  return image;
}

}  // namespace gsph::render
