// Pins render/splat.h and render/tile_bins.h: a splat's footprint and row spans hold every pixel
// that can contribute to the image (so the pruning changes no pixel),
// and binning puts each splat once into each tile of its footprint, sorted front to back.
#include "render/splat.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/tile_bins.h"
#include "scene_builders.h"

namespace gsph::render {
namespace {

Camera small_camera() {
  Camera camera;  // identity pose: looks along +z
  camera.width_px = 75;
  camera.height_px = 53;
  camera.focal_x_px = camera.focal_y_px = 60;
  return camera;
}

std::vector<ProjectedGaussian> project_all(const ParticleSet& scene, const Camera& camera) {
  std::vector<ProjectedGaussian> projected;
  for (std::size_t i = 0; i < scene.size(); ++i)
    projected.push_back(
        project_gaussian(camera, scene.position_m[i], scene.covariance_m2[i], scene.opacity[i]));
  return projected;
}

// Whether composite_splats' exponent test accepts pixel (x, y): the same float operations.
bool passes_exponent_test(const Splat& s, int x, int y) {
  const float dx = s.x_px - float(x), dy = s.y_px - float(y);
  const float power = -0.5f * (s.conic_xx * dx * dx + s.conic_yy * dy * dy) - s.conic_xy * dx * dy;
  return power <= 0.0f && power >= s.skip_below;
}

TEST(Splat, FootprintAndSpansHoldEveryPixelThatCanContribute) {
  // Exact set inclusion, no tolerance: every pixel with splat_alpha > 0, and every pixel the
  // compositor's exponent test accepts, lies in the footprint's tiles, the row range and its row's
  // column span. The bounds are derived with rounding margins (splat.h); this pins them.
  const Camera camera = small_camera();
  int narrowed = 0, checked_pixels = 0;
  // Anisotropic (axis ratios up to 150, then 300 as needles), opacities in (0, 1], some across the
  // image border.
  for (const ParticleSet& scene : {test::random_scene(5, 400, 0, 1.2, 0.9, 0.25, 3.0, 0.002, 0.3),
                                   test::random_scene(6, 400, 0, 1.2, 0.9, 0.25, 3.0, 0.002, 0.3),
                                   test::random_scene(9, 400, 0, 1.0, 0.8, 0.3, 3.0, 0.001, 0.3)}) {
    for (const ProjectedGaussian& g : project_all(scene, camera)) {
      if (!g.visible) continue;
      const PreparedSplat prepared = prepare_splat(g, Eigen::Vector3f(1, 1, 1));
      const SplatFootprint& f = prepared.footprint;
      const Splat& s = prepared.splat;
      if (!f.empty()) {
        EXPECT_TRUE(g.tiles.contains(f.x_begin, f.y_begin) && g.tiles.contains(f.x_end - 1, f.y_end - 1));
        narrowed += (f.x_end - f.x_begin) * (f.y_end - f.y_begin) <
                    (g.tiles.x_end - g.tiles.x_begin) * (g.tiles.y_end - g.tiles.y_begin);
      }
      for (int ty = g.tiles.y_begin; ty < g.tiles.y_end; ++ty)
        for (int tx = g.tiles.x_begin; tx < g.tiles.x_end; ++tx)
          for (int y = ty * kTileSize; y < std::min((ty + 1) * kTileSize, camera.height_px); ++y)
            for (int x = tx * kTileSize; x < std::min((tx + 1) * kTileSize, camera.width_px); ++x) {
              const bool lit = splat_alpha(g, float(x), float(y)) > 0.0f;
              if (!lit && !passes_exponent_test(s, x, y)) continue;
              EXPECT_TRUE(passes_exponent_test(s, x, y));  // the test never drops a lit pixel
              ++checked_pixels;
              const bool in_footprint = tx >= f.x_begin && tx < f.x_end && ty >= f.y_begin && ty < f.y_end;
              ASSERT_TRUE(in_footprint)
                  << "pixel " << x << "," << y << " of a splat at " << g.x_px << "," << g.y_px;
              const float dy = s.y_px - float(y);
              const float radicand = s.span_quadratic * dy * dy + s.span_constant;
              ASSERT_LE(std::abs(dy), s.reach_y_px);
              ASSERT_GE(radicand, 0.0f);
              ASSERT_LE(std::abs(float(x) - (s.x_px + s.span_slope * dy)),
                        std::sqrt(radicand) + s.span_margin_px)
                  << "pixel " << x << "," << y << " of a splat at " << g.x_px << "," << g.y_px;
            }
    }
  }
  std::cout << narrowed << " footprints narrower than the 3DGS rectangle; " << checked_pixels
            << " pixels checked\n";
  EXPECT_GT(narrowed, 50);  // the scene exercises the narrowing
}

TEST(TileBins, EachSplatOncePerFootprintTileSortedFrontToBack) {
  const Camera camera = small_camera();
  const TileGrid grid = tile_grid(camera);
  const ParticleSet scene = test::random_scene(7, 500, 0, 1.2, 0.9, 0.1, 3.0, 0.005, 0.2);
  std::vector<SplatFootprint> footprints;
  for (const ProjectedGaussian& g : project_all(scene, camera))
    footprints.push_back(g.visible ? prepare_splat(g, Eigen::Vector3f(1, 1, 1)).footprint : SplatFootprint{});
  TileBins bins = bin_into_tiles(footprints, grid);
  std::vector<std::uint64_t> scratch;
  for (int ty = 0; ty < grid.tiles_y; ++ty) {
    for (int tx = 0; tx < grid.tiles_x; ++tx) {
      const std::size_t tile = std::size_t(ty) * grid.tiles_x + tx;
      const std::span<std::uint64_t> keys(bins.keys.data() + bins.begin[tile],
                                          bins.begin[tile + 1] - bins.begin[tile]);
      sort_tile_front_to_back(keys, scratch);
      std::vector<std::uint64_t> expected;  // brute force: every footprint covering this tile
      for (std::size_t i = 0; i < footprints.size(); ++i) {
        const SplatFootprint& f = footprints[i];
        if (tx >= f.x_begin && tx < f.x_end && ty >= f.y_begin && ty < f.y_end)
          expected.push_back(depth_index_key(f.depth_m, Index(i)));
      }
      std::sort(expected.begin(), expected.end());
      EXPECT_TRUE(std::equal(keys.begin(), keys.end(), expected.begin(), expected.end())) << "tile " << tile;
      for (std::size_t k = 1; k < keys.size(); ++k)
        EXPECT_LE(footprints[key_gaussian_index(keys[k - 1])].depth_m,
                  footprints[key_gaussian_index(keys[k])].depth_m);
    }
  }
  EXPECT_GT(bins.keys.size(), footprints.size());  // multi-tile splats are present
}

}  // namespace
}  // namespace gsph::render
