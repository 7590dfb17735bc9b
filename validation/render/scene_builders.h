// Small Gaussian scenes built in code for the renderer tests: single Gaussians with a chosen colour,
// and random anisotropic clouds in front of a camera.
#pragma once
#include <random>

#include "core/particle_set.h"
#include "gaussian/spherical_harmonics.h"

namespace gsph::render::test {

// Appends one Gaussian with covariance `covariance_m2`, opacity and a degree-`degree` SH whose only
// non-zero coefficient is the DC of `color` (so it renders as `color` from every direction).
inline void add_gaussian(ParticleSet& scene, const Vec3& position, const Mat3& covariance_m2,
                         double opacity, const Eigen::Vector3f& color) {
  const std::size_t i = scene.size();
  scene.resize(i + 1);
  scene.position_m[i] = position;
  scene.covariance_m2[i] = covariance_m2;
  scene.opacity[i] = opacity;
  const Eigen::Vector3f dc = gaussian::sh_dc_from_color(color);
  float* coeffs = scene.sh_coefficients.data() + i * 3 * scene.sh_coefficients_per_channel();
  for (int k = 0; k < 3 * scene.sh_coefficients_per_channel(); ++k) coeffs[k] = 0;
  coeffs[0] = dc.x();
  coeffs[1] = dc.y();
  coeffs[2] = dc.z();
}

inline Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

// `count` Gaussians in the camera-frame box [-x_extent, x_extent] x [-y_extent, y_extent] x
// [z_min, z_max] (camera at the origin looking along +z), anisotropic with axis scales in
// [scale_min, scale_max], opacity uniform in (0, 1], random SH of `degree` (coefficients within
// +-0.4 beyond the DC).
inline ParticleSet random_scene(std::uint32_t seed, int count, int degree, double x_extent,
                                double y_extent, double z_min, double z_max, double scale_min,
                                double scale_max) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleSet scene;
  scene.sh_degree = degree;
  scene.resize(0);
  for (int i = 0; i < count; ++i) {
    const Vec3 position((2 * unit(rng) - 1) * x_extent, (2 * unit(rng) - 1) * y_extent,
                        z_min + unit(rng) * (z_max - z_min));
    const Mat3 rotation = random_rotation(rng);
    Vec3 scales;
    for (int k = 0; k < 3; ++k) scales[k] = scale_min + unit(rng) * (scale_max - scale_min);
    const Mat3 covariance = rotation * scales.array().square().matrix().asDiagonal() * rotation.transpose();
    const Eigen::Vector3f color(float(unit(rng)), float(unit(rng)), float(unit(rng)));
    add_gaussian(scene, position, covariance, 1.0 - unit(rng), color);
    float* coeffs = scene.sh_coefficients.data() + i * 3 * scene.sh_coefficients_per_channel();
    for (int k = 3; k < 3 * scene.sh_coefficients_per_channel(); ++k) coeffs[k] = float(0.8 * unit(rng) - 0.4);
  }
  return scene;
}

}  // namespace gsph::render::test
