#include "io/ply_convert.h"

#include <cmath>

#include "core/errors.h"
#include "core/covariance.h"
#include "io/ply_reader.h"
#include "io/ply_writer.h"

namespace gsph::io {

ParticleSet to_particle_set(const GaussianCloud& cloud) {
  const std::size_t n = cloud.size();
  ParticleSet particles;
  particles.sh_degree = cloud.sh_degree;
  particles.resize(n);
  const int per_channel = particles.sh_coefficients_per_channel();
  const int rest = cloud.rest_per_gaussian();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    particles.position_m[i] = Vec3(cloud.position[3 * i], cloud.position[3 * i + 1],
                                   cloud.position[3 * i + 2]).cast<double>();
    const Vec3 scale(std::exp(double(cloud.log_scale[3 * i])), std::exp(double(cloud.log_scale[3 * i + 1])),
                     std::exp(double(cloud.log_scale[3 * i + 2])));
    const float* q = &cloud.rotation_wxyz[4 * i];
    particles.covariance_m2[i] = covariance_from_scale_rotation(
        scale, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
    particles.opacity[i] = activate_opacity(cloud.opacity_logit[i]);
    float* sh = &particles.sh_coefficients[i * 3 * per_channel];
    for (int c = 0; c < 3; ++c) {
      sh[c] = cloud.sh_dc[3 * i + c];
      for (int k = 1; k < per_channel; ++k)
        sh[3 * k + c] = cloud.sh_rest[i * rest + c * (per_channel - 1) + (k - 1)];
    }
  }
  return particles;
}

GaussianCloud to_gaussian_cloud(const ParticleSet& particles) {
  const std::size_t n = particles.size();
  GaussianCloud cloud;
  cloud.sh_degree = particles.sh_degree;
  cloud.has_normals = false;
  cloud.resize(n);
  const int per_channel = particles.sh_coefficients_per_channel();
  const int rest = cloud.rest_per_gaussian();
  GSPH_CHECK(particles.sh_coefficients.size() == n * 3 * per_channel, "SH block per particle");
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) cloud.position[3 * i + c] = static_cast<float>(particles.position_m[i][c]);
    const ScaleRotation sr = scale_rotation_from_covariance(particles.covariance_m2[i]);
    for (int c = 0; c < 3; ++c) cloud.log_scale[3 * i + c] = static_cast<float>(std::log(sr.scale_m[c]));
    const double wxyz[4] = {sr.rotation.w(), sr.rotation.x(), sr.rotation.y(), sr.rotation.z()};
    for (int c = 0; c < 4; ++c) cloud.rotation_wxyz[4 * i + c] = static_cast<float>(wxyz[c]);
    cloud.opacity_logit[i] = static_cast<float>(opacity_to_logit(particles.opacity[i]));
    const float* sh = &particles.sh_coefficients[i * 3 * per_channel];
    for (int c = 0; c < 3; ++c) {
      cloud.sh_dc[3 * i + c] = sh[c];
      for (int k = 1; k < per_channel; ++k)
        cloud.sh_rest[i * rest + c * (per_channel - 1) + (k - 1)] = sh[3 * k + c];
    }
  }
  return cloud;
}

void write_particles_ply(const std::string& path, const ParticleSet& particles, PlyFormat format) {
  write_ply(path, to_gaussian_cloud(particles), format);
}

}  // namespace gsph::io
