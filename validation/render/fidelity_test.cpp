// The rendering fidelity measure (render/fidelity.h, render/fluid_silhouette.h): the validation
// case fidelity_sphere (docs/validation.md#fidelity_sphere), the pixel rays against the camera's
// forward projection, and the mask figures on hand-made masks.
#include <gtest/gtest.h>

#include "render/fidelity.h"
#include "validation/cases/expect_case.h"
#include "validation/fidelity_sphere.h"

namespace gsph::render {
namespace {

TEST(FidelitySphere, AllMetricsPass) {
  validation::expect_all_metrics_pass(validation::run_fidelity_sphere({validation::build_report_dir()}));
}

TEST(Fidelity, PixelRayPassesThroughThePixelCentre) {
  const Camera camera = look_at_camera(Vec3(1.2, -0.7, 0.5), Vec3(0.1, 0.2, 0.05), Vec3(0, 0, 1), 0.9, 64, 48);
  for (int j = 0; j < 48; j += 7)
    for (int i = 0; i < 64; i += 5) {
      const PixelRay ray = pixel_ray(camera, i, j);
      const Eigen::Vector2d image = project_to_image(camera, ray.origin_m + 2.5 * ray.direction);
      EXPECT_NEAR(image.x(), i + 0.5, 1e-9);
      EXPECT_NEAR(image.y(), j + 0.5, 1e-9);
      const Vec3 in_camera =
          camera.world_to_camera_rotation * (ray.origin_m + 2.5 * ray.direction) + camera.world_to_camera_translation;
      EXPECT_NEAR(in_camera.z(), 2.5, 1e-12);  // unit view depth per unit of the direction
    }
}

TEST(Fidelity, MaskFiguresAreTheirRatios) {
  //            covered: 1 1 1 1 0 0 0 0 0 0
  //            fluid:   1 1 0 0 1 1 1 0 0 0
  const std::vector<std::uint8_t> covered = {1, 1, 1, 1, 0, 0, 0, 0, 0, 0};
  const std::vector<std::uint8_t> fluid = {1, 1, 0, 0, 1, 1, 1, 0, 0, 0};
  const MaskComparison m = compare_masks(covered, fluid);
  EXPECT_EQ(m.covered_px, 4u);
  EXPECT_EQ(m.fluid_px, 5u);
  EXPECT_EQ(m.both_px, 2u);
  EXPECT_DOUBLE_EQ(m.iou, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.covered_outside_fraction, 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.fluid_uncovered_fraction, 3.0 / 5.0);
  const MaskComparison empty = compare_masks(std::vector<std::uint8_t>(4, 0), std::vector<std::uint8_t>(4, 0));
  EXPECT_EQ(empty.iou, 1.0);
  EXPECT_EQ(empty.covered_outside_fraction, 0.0);
  EXPECT_EQ(empty.fluid_uncovered_fraction, 0.0);
}

TEST(Fidelity, CoverageIsAlphaAtTheThreshold) {
  Image image;
  image.width_px = 4;
  image.height_px = 1;
  image.alpha = {0.0f, 0.4999f, 0.5f, 0.9f};
  EXPECT_EQ(coverage_mask(image, 0.5), (std::vector<std::uint8_t>{0, 0, 1, 1}));
}

}  // namespace
}  // namespace gsph::render
