// Pins render/projection.h: the EWA 2D covariance is J W Sigma W^T J^T + 0.3 I with J the Jacobian
// of the perspective map (checked by finite differences), clamped outside 1.3 tan(fov/2); the
// radius is ceil(3 sqrt(lambda_max)); the tile rectangle follows 3DGS's getRect.
#include "render/projection.h"

#include <gtest/gtest.h>

#include "render/camera.h"

namespace gsph::render {
namespace {

Camera test_camera() {
  return look_at_camera(Vec3(0.3, -3, 0.5), Vec3(0, 0, 0.2), Vec3(0, 0, 1), 0.8, 96, 64);
}

// Pixel-index position of a world point, written with project_to_image (the camera's definition).
Eigen::Vector2d pixel_position(const Camera& camera, const Vec3& x) {
  return project_to_image(camera, x) - Eigen::Vector2d(0.5, 0.5);
}

TEST(Projection, CovarianceIsJacobianSandwichPlusDilation) {
  // Central differences of the projection with step 1e-5 m: truncation ~ step^2 * (second
  // derivative ~ f/z^2 * (|x|/z)) ~ 1e-9 px/m relative; round-off ~ 1e-16 * 100 / 1e-5 = 1e-9.
  // So the finite-difference Jacobian is good to ~1e-6 relative; the covariance is stored in float
  // (relative 6e-8). Tolerance: 1e-5 relative.
  const Camera camera = test_camera();
  const Vec3 mean(0.2, 0.1, 0.4);
  Mat3 covariance;
  covariance << 0.004, 0.001, -0.0005, 0.001, 0.002, 0.0003, -0.0005, 0.0003, 0.003;
  const ProjectedGaussian g = project_gaussian(camera, mean, covariance, 0.7);
  ASSERT_TRUE(g.visible);
  Eigen::Matrix<double, 2, 3> jacobian;
  const double step = 1e-5;
  for (int k = 0; k < 3; ++k) {
    const Vec3 offset = step * Vec3::Unit(k);
    jacobian.col(k) = (pixel_position(camera, mean + offset) - pixel_position(camera, mean - offset)) / (2 * step);
  }
  Eigen::Matrix2d expected = jacobian * covariance * jacobian.transpose();
  expected.diagonal().array() += 0.3;
  const Eigen::Matrix2d conic = expected.inverse();
  EXPECT_NEAR(g.cov_xx, expected(0, 0), 1e-5 * expected(0, 0));
  EXPECT_NEAR(g.cov_yy, expected(1, 1), 1e-5 * expected(1, 1));
  EXPECT_NEAR(g.conic_xx, conic(0, 0), 1e-5 * std::abs(conic(0, 0)));
  EXPECT_NEAR(g.conic_xy, conic(0, 1), 1e-5 * std::abs(conic(0, 0)));
  EXPECT_NEAR(g.conic_yy, conic(1, 1), 1e-5 * std::abs(conic(1, 1)));
  const Eigen::Vector2d mean_px = pixel_position(camera, mean);
  EXPECT_NEAR(g.x_px, mean_px.x(), 1e-4);  // float storage of ~50 px: 4e-6 px
  EXPECT_NEAR(g.y_px, mean_px.y(), 1e-4);
  // Radius from the larger eigenvalue of the dilated covariance.
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(expected).eigenvalues().maxCoeff();
  EXPECT_EQ(g.radius_px, int(std::ceil(3 * std::sqrt(lambda_max))));
  EXPECT_NEAR(g.depth_m, (camera.world_to_camera_rotation * mean + camera.world_to_camera_translation).z(), 1e-6);
}

TEST(Projection, JacobianIsClampedOutsideTheWidenedFrustum) {
  // Beyond x/z = 1.3 tan(fov_x/2) the Jacobian is evaluated at the clamp, so two Gaussians at the
  // same depth at 2x and 3x tan(fov/2) get the same 2D covariance (to float storage, 1e-6 rel.)
  // while one inside the limit does not.
  Camera camera;
  camera.width_px = 64;
  camera.height_px = 64;
  camera.focal_x_px = camera.focal_y_px = 32;  // tan(fov/2) = 1
  const Mat3 covariance = 0.01 * Mat3::Identity();
  const double z = 1;
  // 1.3 tan = 1.3; radius keeps these in tiles? Far off-image means touch no tile: widen the
  // covariance so the tile rectangle stays non-empty.
  const Mat3 wide = 40.0 * covariance;
  const ProjectedGaussian at2 = project_gaussian(camera, Vec3(2 * z, 0, z), wide, 1);
  const ProjectedGaussian at3 = project_gaussian(camera, Vec3(3 * z, 0, z), wide, 1);
  const ProjectedGaussian at1 = project_gaussian(camera, Vec3(1 * z, 0, z), wide, 1);
  ASSERT_TRUE(at2.visible && at3.visible && at1.visible);
  EXPECT_NEAR(at2.cov_xx, at3.cov_xx, 1e-6 * at2.cov_xx);
  EXPECT_NEAR(at2.cov_yy, at3.cov_yy, 1e-6 * at2.cov_yy);
  EXPECT_GT(std::abs(at1.cov_xx - at2.cov_xx), 0.1 * at2.cov_xx);
}

TEST(Projection, NearPlaneCullsAtPointTwo) {
  Camera camera;
  camera.width_px = camera.height_px = 32;
  camera.focal_x_px = camera.focal_y_px = 32;
  EXPECT_FALSE(project_gaussian(camera, Vec3(0, 0, 0.2), 1e-4 * Mat3::Identity(), 1).visible);
  EXPECT_FALSE(project_gaussian(camera, Vec3(0, 0, -1), 1e-4 * Mat3::Identity(), 1).visible);
  EXPECT_TRUE(project_gaussian(camera, Vec3(0, 0, 0.2001), 1e-4 * Mat3::Identity(), 1).visible);
}

TEST(Projection, TileRectangleFollowsGetRect) {
  // 3DGS getRect: [floor((x - r)/16), floor((x + r + 15)/16)) clamped to the grid.
  Camera camera;
  camera.width_px = 100;  // 7 tiles across (the last one partial)
  camera.height_px = 40;  // 3 tiles down
  camera.focal_x_px = camera.focal_y_px = 50;
  const ProjectedGaussian g = project_gaussian(camera, Vec3(0, 0, 5), 1e-4 * Mat3::Identity(), 1);
  ASSERT_TRUE(g.visible);
  // x = 49.5, y = 19.5; tiny Gaussian: 2D variance 0.3 + (50 * 0.01 / 5)^2 = 0.31 on both axes, so
  // lambda_max = 0.31 + sqrt(max(0.1, 0)) (3DGS's floor) = 0.626 and radius ceil(3 * 0.791) = 3.
  EXPECT_EQ(g.radius_px, 3);
  EXPECT_EQ(g.tiles.x_begin, int(std::floor((49.5 - 3) / 16)));
  EXPECT_EQ(g.tiles.x_end, int(std::floor((49.5 + 3 + 15) / 16)));
  EXPECT_EQ(g.tiles.y_begin, 1);
  EXPECT_EQ(g.tiles.y_end, 2);
  // A mean at x = -4.5 px, more than its radius left of the image, touches no tile: culled.
  const double far_left = (-4.5 - 49.5) * 5 / 50;
  EXPECT_FALSE(project_gaussian(camera, Vec3(far_left, 0, 5), 1e-4 * Mat3::Identity(), 1).visible);
}

}  // namespace
}  // namespace gsph::render
