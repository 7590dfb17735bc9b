// Pins the renderer on real data: the shipped donut scene (a trained 3DGS .ply), seen from the
// front, has the mean colour, coverage and layout of the reference image
// validation/data/donut_front_small.png (how it was made: donut_front_small.png.SOURCE.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "io/ply_convert.h"
#include "io/ply_reader.h"
#include "render/png_image.h"
#include "render/rasterizer.h"

namespace gsph::render {
namespace {

struct ImageStatistics {
  Eigen::Vector3d mean_color_top = Eigen::Vector3d::Zero();     // premultiplied (over black)
  Eigen::Vector3d mean_color_bottom = Eigen::Vector3d::Zero();  // rows in the lower half
  double coverage = 0;                                          // mean alpha
  Eigen::Vector2d coverage_centroid_px = Eigen::Vector2d::Zero();
};

// `premultiplied(x, y)` is the colour over black, `alpha(x, y)` the coverage.
template <class Colour, class Alpha>
ImageStatistics statistics(int width, int height, Colour premultiplied, Alpha alpha) {
  ImageStatistics s;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double a = alpha(x, y);
      (y < height / 2 ? s.mean_color_top : s.mean_color_bottom) += premultiplied(x, y);
      s.coverage += a;
      s.coverage_centroid_px += a * Eigen::Vector2d(x + 0.5, y + 0.5);
    }
  }
  s.coverage_centroid_px /= s.coverage;
  const double half = double(width) * (height / 2);
  s.mean_color_top /= half;
  s.mean_color_bottom /= double(width) * height - half;
  s.coverage /= double(width) * height;
  return s;
}

TEST(DonutRender, FrontViewMatchesTheReferenceStatistics) {
  const std::string scene_path = std::string(GSPH_SOURCE_DIR) + "/cases/scenes/gshairlod_donut_fused.ply";
  const std::string reference_path = std::string(GSPH_SOURCE_DIR) + "/validation/data/donut_front_small.png";
  const ParticleSet scene = io::to_particle_set(io::read_ply(scene_path).cloud);
  // The reference's camera (SOURCE.md): `gsph render`'s default orbit fitted to the scene.
  const OrbitCameraSettings orbit = fit_orbit_to_points(OrbitCameraSettings{}, scene.position_m, 200, 200);
  const Image image = rasterize(scene, orbit_camera(orbit, 0, 200, 200), {});
  const Image reference = read_png(reference_path);
  ASSERT_EQ(reference.width_px, 200);
  ASSERT_EQ(reference.height_px, 200);

  const ImageStatistics rendered = statistics(
      200, 200, [&](int x, int y) { return image.pixel(x, y).cast<double>().eval(); },
      [&](int x, int y) { return double(image.alpha[y * 200 + x]); });
  const ImageStatistics stored = statistics(
      200, 200,
      [&](int x, int y) { return (reference.pixel(x, y).cast<double>() * reference.alpha[y * 200 + x]).eval(); },
      [&](int x, int y) { return double(reference.alpha[y * 200 + x]); });
  std::cout << "coverage " << rendered.coverage << " (reference " << stored.coverage << "), top colour "
            << rendered.mean_color_top.transpose() << " (" << stored.mean_color_top.transpose() << "), bottom "
            << rendered.mean_color_bottom.transpose() << " (" << stored.mean_color_bottom.transpose() << ")\n";
  // The reference holds 8-bit straight colour and alpha: each rounds by <= 0.5/255, so a pixel's
  // premultiplied colour is off by <= 1/255 = 0.004 and so is any mean of them. A different libm exp
  // or compiler may move single splats at the 1/255 cut-off. Loosely: 0.01 on every mean (2.5
  // levels). For scale: the icing (top) and dough (bottom) halves differ by 0.12 in red.
  const double tolerance = 0.01;
  EXPECT_NEAR(rendered.coverage, stored.coverage, tolerance);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(rendered.mean_color_top[c], stored.mean_color_top[c], tolerance) << "channel " << c;
    EXPECT_NEAR(rendered.mean_color_bottom[c], stored.mean_color_bottom[c], tolerance) << "channel " << c;
  }
  // Layout: a mirrored or shifted view moves the coverage centroid by pixels; rounding moves it
  // by well under 0.5 px.
  EXPECT_LT((rendered.coverage_centroid_px - stored.coverage_centroid_px).norm(), 0.5);
  // What the picture shows (looked at): the donut fills about a third of the frame; pink icing with
  // blue sprinkles on top (blue and red above green), beige dough below (red above green and blue).
  EXPECT_GT(rendered.coverage, 0.2);
  EXPECT_LT(rendered.coverage, 0.6);
  EXPECT_GT(rendered.mean_color_top.z(), rendered.mean_color_top.y());
  EXPECT_GT(rendered.mean_color_top.x(), rendered.mean_color_top.y());
  EXPECT_GT(rendered.mean_color_bottom.x(), rendered.mean_color_bottom.y() + 0.03);
  EXPECT_GT(rendered.mean_color_bottom.x(), rendered.mean_color_bottom.z() + 0.03);
}

}  // namespace
}  // namespace gsph::render
