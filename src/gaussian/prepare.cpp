#include "gaussian/prepare.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/errors.h"

namespace gsph::gaussian {

void bounding_box(const ParticleSet& particles, Vec3& min_m, Vec3& max_m) {
  GSPH_CHECK(particles.size() > 0, "bounding box of an empty set");
  min_m = max_m = particles.position_m[0];
  for (const Vec3& x : particles.position_m) {
    min_m = min_m.cwiseMin(x);
    max_m = max_m.cwiseMax(x);
  }
}

Mat3 up_axis_rotation(UpAxis up) {
  Mat3 r;
  switch (up) {
    case UpAxis::plus_z: return Mat3::Identity();
    case UpAxis::minus_z: r << 1, 0, 0, 0, -1, 0, 0, 0, -1; return r;  // half turn about x
    case UpAxis::plus_y: r << 1, 0, 0, 0, 0, -1, 0, 1, 0; return r;   // +90 deg about x
    case UpAxis::minus_y: r << 1, 0, 0, 0, 0, 1, 0, -1, 0; return r;  // -90 deg about x
    case UpAxis::plus_x: r << 0, 0, -1, 0, 1, 0, 1, 0, 0; return r;   // -90 deg about y
    case UpAxis::minus_x: r << 0, 0, 1, 0, 1, 0, -1, 0, 0; return r;  // +90 deg about y
  }
  return Mat3::Identity();
}

ParticleSet prepare_scene(const ParticleSet& scene, const PrepareSettings& settings,
                          PrepareReport* report) {
  PrepareReport r;
  r.input_count = scene.size();
  ParticleSet out;
  out.sh_degree = scene.sh_degree;
  for (std::size_t i = 0; i < scene.size(); ++i)
    if (scene.opacity[i] >= settings.min_opacity) out.append_from(scene, i);
  r.dropped_low_opacity = scene.size() - out.size();
  if (out.size() == 0)
    throw InputError("", "prepare.min_opacity",
                     "a threshold that keeps at least one Gaussian",
                     std::to_string(settings.min_opacity) + " drops all " +
                         std::to_string(scene.size()));

  if (settings.rotation_angle_deg != 0) {
    if (settings.rotation_axis.norm() == 0)
      throw InputError("", "prepare.rotation_axis", "a non-zero axis for a rotation", "[0, 0, 0]");
    const double angle = settings.rotation_angle_deg * std::numbers::pi / 180.0;
    r.rotation = Eigen::AngleAxisd(angle, settings.rotation_axis.normalized()).toRotationMatrix();
  }
  if (settings.up != UpAxis::plus_z) r.rotation = Mat3(r.rotation * up_axis_rotation(settings.up));
  for (std::size_t i = 0; i < out.size(); ++i) out.position_m[i] = r.rotation * out.position_m[i];

  if (settings.normalize) {
    Vec3 lo, hi;
    bounding_box(out, lo, hi);
    const double longest = (hi - lo).maxCoeff();
    if (!(longest > 0))
      throw InputError("", "prepare.normalize", "a scene with an extent to scale",
                       "all centres at one point");
    r.scale = settings.longest_side_m / longest;
    r.translation_m = settings.center_m - r.scale * 0.5 * (lo + hi);
  }
  // The rotation was applied to the positions above; the affine part now, and the covariance
  // of x' = s R x transforms as Sigma' = s^2 R Sigma R^T.
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.position_m[i] = r.scale * out.position_m[i] + r.translation_m;
    const Mat3 sigma = r.scale * r.scale * r.rotation * out.covariance_m2[i] * r.rotation.transpose();
    out.covariance_m2[i] = 0.5 * (sigma + sigma.transpose());  // keep it exactly symmetric
  }
  // View-dependent SH (degree >= 1) were trained in the unturned frame: starting the accumulated
  // deformation at F = R makes the renderer evaluate them along R^T d (gaussian/sh_rotation.h).
  const bool turned = !r.rotation.isIdentity(0.0);
  if (turned && (out.sh_degree >= 1 || !out.deformation.empty())) {
    if (out.deformation.empty()) out.deformation.assign(out.size(), Mat3::Identity());
    for (Mat3& f : out.deformation) f = r.rotation * f;
  }
  if (report != nullptr) *report = r;
  return out;
}

}  // namespace gsph::gaussian
