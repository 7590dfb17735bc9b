// Pins render/rasterizer.h: the tiled renderer equals a brute-force per-pixel compositor using the
// same 3DGS rules, is bitwise thread-count independent, draws a head-on isotropic Gaussian as the
// analytic 2D Gaussian, renders degree-0 colours exactly, and shows the background where empty.
#include "render/rasterizer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "render/projection.h"
#include "scene_builders.h"

namespace gsph::render {
namespace {

Camera camera_at_origin(int width, int height, double focal_px) {
  Camera camera;  // identity pose: looks along +z, x right, y down
  camera.width_px = width;
  camera.height_px = height;
  camera.focal_x_px = focal_px;
  camera.focal_y_px = focal_px;
  return camera;
}

// Every pixel against every Gaussian, no tile lists: a Gaussian reaches a pixel when the pixel's
// tile lies in the Gaussian's tile rectangle (the reference's binning rule); order by depth, then
// index; composite with the reference's per-pixel rule written out here.
Image brute_force_render(const ParticleSet& scene, const Camera& camera, const Eigen::Vector3f& background) {
  std::vector<ProjectedGaussian> projected;
  for (std::size_t i = 0; i < scene.size(); ++i)
    projected.push_back(project_gaussian(camera, scene.position_m[i], scene.covariance_m2[i], scene.opacity[i]));
  const std::vector<Eigen::Vector3f> colors = view_dependent_colors(scene, camera, {});
  std::vector<Index> order(scene.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return projected[a].depth_m < projected[b].depth_m; });
  Image image;
  image.width_px = camera.width_px;
  image.height_px = camera.height_px;
  image.rgb.resize(3 * camera.width_px * camera.height_px);
  image.alpha.resize(camera.width_px * camera.height_px);
  for (int y = 0; y < camera.height_px; ++y) {
    for (int x = 0; x < camera.width_px; ++x) {
      float transmittance = 1.0f;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const Index i : order) {
        const ProjectedGaussian& g = projected[i];
        if (!g.visible || !g.tiles.contains(x / kTileSize, y / kTileSize)) continue;
        const float dx = g.x_px - float(x), dy = g.y_px - float(y);
        const float power = -0.5f * (g.conic_xx * dx * dx + g.conic_yy * dy * dy) - g.conic_xy * dx * dy;
        if (power > 0.0f) continue;
        const float alpha = std::min(0.99f, g.opacity * std::exp(power));
        if (alpha < 1.0f / 255.0f) continue;
        const float test_t = transmittance * (1.0f - alpha);
        if (test_t < 1e-4f) break;
        for (int ch = 0; ch < 3; ++ch) sum[ch] += colors[i][ch] * (alpha * transmittance);
        transmittance = test_t;
      }
      const std::size_t p = std::size_t(y) * camera.width_px + x;
      for (int ch = 0; ch < 3; ++ch) image.rgb[3 * p + ch] = sum[ch] + transmittance * background[ch];
      image.alpha[p] = 1.0f - transmittance;
    }
  }
  return image;
}

float max_difference(const Image& a, const Image& b) {
  float worst = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) worst = std::max(worst, std::abs(a.rgb[k] - b.rgb[k]));
  for (std::size_t k = 0; k < a.alpha.size(); ++k) worst = std::max(worst, std::abs(a.alpha[k] - b.alpha[k]));
  return worst;
}

// 75 x 53 px: partial tiles on the right and bottom. Depths from 0.05 to 3 m put Gaussians behind,
// across and beyond the 0.2 m near plane; x/y beyond the frustum put some across the image border.
ParticleSet straddling_scene(std::uint32_t seed, int degree) {
  ParticleSet scene = test::random_scene(seed, 300, degree, 1.2, 0.9, 0.05, 3.0, 0.005, 0.15);
  // Means exactly on tile borders (pixel-index 15.5, 31.5, ... lies between two tiles' pixels).
  for (int k = 0; k < 20; ++k) {
    const double z = 0.5 + 0.1 * k;
    const double x_px = 16.0 * (1 + k % 4) - 0.5, y_px = 16.0 * (1 + k % 3) - 0.5;
    scene.position_m[k] = Vec3((x_px - 37) * z / 60, (y_px - 26) * z / 60, z);
  }
  return scene;
}

TEST(Rasterizer, TiledMatchesBruteForceOnRandomScenes) {
  // Both composite the same float operations in the same order per pixel, so they should agree
  // exactly; 1e-6 per channel leaves room for a compiler contracting a multiply-add.
  const Camera camera = camera_at_origin(75, 53, 60);
  const Eigen::Vector3f background(0.2f, 0.4f, 0.6f);
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    const ParticleSet scene = straddling_scene(seed, seed % 4);
    RasterizeSettings settings;
    settings.background = background;
    const Image tiled = rasterize(scene, camera, settings);
    const Image reference = brute_force_render(scene, camera, background);
    const float difference = max_difference(tiled, reference);
    std::cout << "seed " << seed << " max |tiled - brute force| = " << difference << "\n";
    EXPECT_LE(difference, 1e-6f);
    // The scene must exercise what it claims: culled, visible and multi-tile Gaussians.
    int culled = 0, multi_tile = 0;
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const ProjectedGaussian g = project_gaussian(camera, scene.position_m[i], scene.covariance_m2[i], 1.0);
      culled += !g.visible;
      multi_tile += g.visible && (g.tiles.x_end - g.tiles.x_begin) * (g.tiles.y_end - g.tiles.y_begin) > 1;
    }
    EXPECT_GT(culled, 10);
    EXPECT_GT(multi_tile, 50);
  }
  // Needle-like and very large splats (axis ratios up to 300) for the per-row pixel spans.
  const ParticleSet needles = test::random_scene(9, 200, 1, 1.0, 0.8, 0.3, 3.0, 0.001, 0.3);
  const float difference = max_difference(rasterize(needles, camera, {}), brute_force_render(needles, camera, {0, 0, 0}));
  std::cout << "needles max |tiled - brute force| = " << difference << "\n";
  EXPECT_LE(difference, 1e-6f);
}

TEST(Rasterizer, BitwiseIdenticalForOneAndTwoThreads) {
  const Camera camera = camera_at_origin(120, 90, 80);
  const ParticleSet scene = test::random_scene(11, 3000, 3, 1.5, 1.2, 0.1, 4.0, 0.01, 0.2);
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Image one = rasterize(scene, camera, {});
  omp_set_num_threads(2);
  const Image two = rasterize(scene, camera, {});
  omp_set_num_threads(threads_before);
  EXPECT_TRUE(one.rgb == two.rgb);
  EXPECT_TRUE(one.alpha == two.alpha);
}

TEST(Rasterizer, HeadOnIsotropicGaussianIsTheAnalytic2dGaussian) {
  // A Gaussian of std s at depth z on the optical axis projects to std^2 = (f s / z)^2 + 0.3 px^2
  // (EWA with J = f/z I, plus the dilation), centred on the middle pixel of an odd-sized image.
  // Pixel = o exp(-r^2 / (2 std^2)) where that is >= 1/255, else background (0). Tolerance 1e-4:
  // float exp and products are good to ~1e-6; a missing dilation would be off by ~0.05.
  const int size = 65;
  const double focal = 60, depth = 2, sigma = 0.05, opacity = 0.8;
  const Camera camera = camera_at_origin(size, size, focal);
  ParticleSet scene;
  scene.resize(0);
  test::add_gaussian(scene, Vec3(0, 0, depth), sigma * sigma * Mat3::Identity(), opacity,
                     Eigen::Vector3f(1, 1, 1));
  const Image image = rasterize(scene, camera, {});
  const double variance_px = std::pow(focal * sigma / depth, 2) + 0.3;
  const int centre = size / 2;
  double worst = 0;
  int lit = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double r2 = double((x - centre) * (x - centre) + (y - centre) * (y - centre));
      double expected = opacity * std::exp(-0.5 * r2 / variance_px);
      if (std::abs(expected - 1.0 / 255) < 1e-5) continue;  // at the cut-off either side is right
      if (expected < 1.0 / 255) expected = 0;
      lit += expected > 0;
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(image.pixel(x, y)[ch] - expected));
    }
  }
  std::cout << "max |image - analytic| = " << worst << " over " << lit << " lit pixels\n";
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(lit, 50);  // the Gaussian spans several pixels (radius about 7 px at 1/255)
}

TEST(Rasterizer, DegreeZeroColourRendersAsThatColour) {
  // At the projected mean the exponent is 0, so alpha = opacity and the pixel is
  // c o + (1 - o) background, from any view direction and for any SH degree with only a DC term.
  // Float rounding of sh_dc_from_color and back: a few ulp; 1e-6.
  const Eigen::Vector3f color(0.2f, 0.6f, 0.9f), background(1.0f, 0.5f, 0.0f);
  for (int degree = 0; degree <= 3; ++degree) {
    for (const Vec3& position : {Vec3(0, 0, 3), Vec3(-0.4, 0.25, 1.5)}) {
      ParticleSet scene;
      scene.sh_degree = degree;
      scene.resize(0);
      test::add_gaussian(scene, position, 0.01 * Mat3::Identity(), 0.7, color);
      const Camera camera = camera_at_origin(64, 64, 50);
      RasterizeSettings settings;
      settings.background = background;
      const Image image = rasterize(scene, camera, settings);
      const ProjectedGaussian g = project_gaussian(camera, position, scene.covariance_m2[0], 0.7);
      // Put the mean on a pixel: evaluate the pixel nearest to it and account for its offset.
      const int x = int(std::lround(g.x_px)), y = int(std::lround(g.y_px));
      const float alpha = splat_alpha(g, float(x), float(y));
      const Eigen::Vector3f expected = color * alpha + (1 - alpha) * background;
      EXPECT_LT((image.pixel(x, y) - expected).cwiseAbs().maxCoeff(), 1e-6f) << "degree " << degree;
      EXPECT_GT(alpha, 0.6f);  // close to the mean: the colour dominates the pixel
    }
  }
}

TEST(Rasterizer, BackgroundShowsWhereNothingIs) {
  // Empty scene, and a Gaussian at 0.19 m (inside the 0.2 m near plane: culled): exact background.
  const Camera camera = camera_at_origin(40, 30, 40);
  RasterizeSettings settings;
  settings.background = Eigen::Vector3f(0.25f, 0.5f, 0.75f);
  ParticleSet scene;
  scene.resize(0);
  for (int pass = 0; pass < 2; ++pass) {
    const Image image = rasterize(scene, camera, settings);
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) {
        EXPECT_EQ(image.pixel(x, y), settings.background);
        EXPECT_EQ(image.alpha[y * 40 + x], 0.0f);
      }
    test::add_gaussian(scene, Vec3(0, 0, 0.19), 0.01 * Mat3::Identity(), 0.9, Eigen::Vector3f(1, 0, 0));
  }
  // Just beyond the near plane the same Gaussian is drawn.
  scene.position_m[0] = Vec3(0, 0, 0.21);
  const Image image = rasterize(scene, camera, settings);
  EXPECT_GT(image.alpha[15 * 40 + 20], 0.9f * 0.9f);
}

TEST(Rasterizer, ShLobesTurnWithTheAccumulatedDeformation) {
  // A degree-1 lobe along +x (basis k=3 is -C1 x) seen along +y: without deformation the view
  // misses the lobe (colour = DC), with F = 90 deg about z (x -> y) it looks straight into it.
  // Both against sh_to_color along the expected rest-frame direction; float rounding 1e-6.
  ParticleSet scene;
  scene.sh_degree = 1;
  scene.resize(0);
  test::add_gaussian(scene, Vec3(0, 0, 0), 0.01 * Mat3::Identity(), 0.8, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  scene.sh_coefficients[3 * 3 + 0] = -1.0f;  // red grows along +x
  const Camera camera = look_at_camera(Vec3(0, -3, 0), Vec3::Zero(), Vec3(0, 0, 1), 0.8, 32, 32);
  const float* coeffs = scene.sh_coefficients.data();
  const Eigen::Vector3f unrotated = view_dependent_colors(scene, camera, {})[0];
  EXPECT_LT((unrotated - gaussian::sh_to_color(1, coeffs, Vec3(0, 1, 0))).cwiseAbs().maxCoeff(), 1e-6f);
  scene.deformation = {Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix()};
  const Eigen::Vector3f rotated = view_dependent_colors(scene, camera, {})[0];
  EXPECT_LT((rotated - gaussian::sh_to_color(1, coeffs, Vec3(1, 0, 0))).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_GT(rotated.x(), unrotated.x() + 0.4f);  // C1 = 0.49: the lobe adds about half a unit of red
}

TEST(Rasterizer, ColourCorrectionIsAppliedToTheSplatColour) {
  // A single Gaussian at a pixel: pixel = correct_color(c) alpha + (1 - alpha) bg, bg = 0.
  const Camera camera = camera_at_origin(33, 33, 40);
  ParticleSet scene;
  scene.resize(0);
  test::add_gaussian(scene, Vec3(0, 0, 2), 0.01 * Mat3::Identity(), 0.5, Eigen::Vector3f(0.8f, 0.6f, 0.4f));
  RasterizeSettings settings;
  settings.color_correction = paper_water_color_correction();
  const Image image = rasterize(scene, camera, settings);
  const Eigen::Vector3f expected =
      0.5f * correct_color(Eigen::Vector3f(0.8f, 0.6f, 0.4f), settings.color_correction);
  EXPECT_LT((image.pixel(16, 16) - expected).cwiseAbs().maxCoeff(), 1e-6f);
}

}  // namespace
}  // namespace gsph::render
