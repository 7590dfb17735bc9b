#include "validation/fidelity_sphere.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaussian/spherical_harmonics.h"
#include "render/fidelity.h"
#include "render/projection.h"
#include "render/rasterizer.h"

namespace gsph::validation {

namespace {

constexpr double kR = 0.005;         // particle radius r, m (the paper's)
constexpr double kH = 4 * kR;        // support h = 4r (docs/design.md#lattice)
constexpr double kRho0 = 1000;       // kg/m^3
constexpr double kBallR = 19 * kR;   // particle centres within this of the centre, m
constexpr int kWidth = 320, kHeight = 240;
constexpr double kOpaque = 0.9;      // opacity of the visible ball
constexpr double kFaint = 0.003;     // below the rasteriser's 1/255 cut-off: renders nothing
constexpr double kThreshold = 0.5;   // render.fidelity.coverage_threshold's default
constexpr double kLevel = 0.5;       // render.fidelity.surface_level's default

const Vec3 kCentre(0.03, -0.02, 0.11);

ParticleSet lattice_ball(double opacity) {
  ParticleSet p;
  p.sh_degree = 0;
  p.resize(0);
  const int n = int(std::ceil(kBallR / (2 * kR)));
  const Eigen::Vector3f dc = gaussian::sh_dc_from_color(Eigen::Vector3f(0.8f, 0.9f, 1.0f));
  for (int c = -n; c <= n; ++c)
    for (int b = -n; b <= n; ++b)
      for (int a = -n; a <= n; ++a) {
        const Vec3 offset = 2 * kR * Vec3(a, b, c);
        if (offset.norm() > kBallR) continue;
        const std::size_t i = p.size();
        p.resize(i + 1);
        p.position_m[i] = kCentre + offset;
        p.mass_kg[i] = kRho0 * std::pow(2 * kR, 3);
        p.density_kg_m3[i] = kRho0;
        p.covariance_m2[i] = kR * kR * Mat3::Identity();
        p.opacity[i] = opacity;
        p.sh_coefficients[3 * i] = dc.x();
        p.sh_coefficients[3 * i + 1] = dc.y();
        p.sh_coefficients[3 * i + 2] = dc.z();
        p.id[i] = Index(i);
      }
  return p;
}

// An oblique camera 1 m away whose view centre is off the ball's centre, so that a mirrored or
// transposed camera transform moves the silhouette.
render::Camera oblique_camera() {
  const double azimuth = 30 * std::numbers::pi / 180, elevation = 25 * std::numbers::pi / 180;
  const Vec3 towards_eye(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                         std::sin(elevation));
  const Vec3 eye = kCentre + 1.0 * towards_eye;
  const Vec3 target = kCentre + Vec3(0.06, -0.05, 0.04);
  return render::look_at_camera(eye, target, Vec3(0, 0, 1), 45 * std::numbers::pi / 180, kWidth, kHeight);
}

// The case's own rays (not render::pixel_ray): camera frame (x right, y down, z forward), pixel
// (i, j) at image point (i + 1/2, j + 1/2), turned to the world by the transpose of the rotation.
struct ReferenceRay {
  Vec3 origin, direction;  // direction of unit view depth
  double slope_sq;         // a^2 + b^2 of its camera-frame direction (a, b, 1)
};
ReferenceRay reference_ray(const render::Camera& camera, int i, int j) {
  const double a = (i + 0.5 - 0.5 * camera.width_px) / camera.focal_x_px;
  const double b = (j + 0.5 - 0.5 * camera.height_px) / camera.focal_y_px;
  const Vec3 in_camera(a, b, 1);
  Vec3 world = Vec3::Zero();
  Vec3 origin = Vec3::Zero();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      world[col] += camera.world_to_camera_rotation(row, col) * in_camera[row];
      origin[col] -= camera.world_to_camera_rotation(row, col) * camera.world_to_camera_translation[row];
    }
  return {origin, world, a * a + b * b};
}

// Distance of the ball's centre from the ray.
double centre_distance(const ReferenceRay& ray) {
  const Vec3 w = kCentre - ray.origin;
  const Vec3 unit = ray.direction.normalized();
  return std::sqrt(std::max(w.squaredNorm() - std::pow(w.dot(unit), 2), 0.0));
}

// The smallest of phi = sum_j (2r)^3 W(x - x_j) over the infinite lattice, over points x of a
// cell (by symmetry the corner octant [0, r]^3, 11 points a side).
double lattice_sum_minimum() {
  const sph::Kernel kernel(sph::KernelType::cubic_spline, kH);
  const double volume = std::pow(2 * kR, 3);
  double least = 1e300;
  for (int c = 0; c <= 10; ++c)
    for (int b = 0; b <= 10; ++b)
      for (int a = 0; a <= 10; ++a) {
        const Vec3 x = kR / 10 * Vec3(a, b, c);
        double phi = 0;
        for (int k = -3; k <= 3; ++k)
          for (int m = -3; m <= 3; ++m)
            for (int l = -3; l <= 3; ++l) {
              const double d = (x - 2 * kR * Vec3(l, m, k)).norm();
              if (d < kH) phi += volume * kernel.value(d);
            }
        least = std::min(least, phi);
      }
  return least;
}

struct Disc {
  std::size_t required = 0, missing = 0;   // pixels that must be in the mask, and of those not in it
  std::size_t forbidden = 0, extra = 0;    // pixels that must not be, and of those in it
};

}  // namespace

CaseResult run_fidelity_sphere(const CaseOptions& /*options*/) {
  CaseResult r;
  r.name = "fidelity_sphere";
  const render::Camera camera = oblique_camera();
  const render::FluidVolumeField field{.kernel = sph::KernelType::cubic_spline,
                                       .support_radius_m = kH,
                                       .rest_density_kg_m3 = kRho0,
                                       .level = kLevel};
  render::RasterizeSettings raster;
  raster.background = Eigen::Vector3f(1, 1, 1);

  // The reference rays, against the camera's forward projection (which the rasteriser uses).
  double reprojection = 0;
  for (int j = 0; j < kHeight; j += 17)
    for (int i = 0; i < kWidth; i += 13) {
      const ReferenceRay ray = reference_ray(camera, i, j);
      const Eigen::Vector2d back = render::project_to_image(camera, ray.origin + 1.0 * ray.direction);
      reprojection = std::max(reprojection, (back - Eigen::Vector2d(i + 0.5, j + 0.5)).norm());
    }
  r.at_most_round_off("reference_rays.max_reprojection_error_px", reprojection, 1e-9,
            "round-off: the case's rays through pixel centres project back onto them");

  const double lattice_min = lattice_sum_minimum();
  r.at_least("lattice_sum_min", lattice_min, kLevel,
             "premise of the inner surface bound: phi of a full lattice neighbourhood reaches the level "
             "everywhere (the cubic spline's lattice sum is 1 - 2.75e-5 at the nodes, "
             "docs/validation.md#kernel_moments)");

  const ParticleSet opaque = lattice_ball(kOpaque);
  const ParticleSet faint = lattice_ball(kFaint);
  r.report("particles", double(opaque.size()), "lattice points within 19 r of the centre");

  // Inner surface bound: x within kBallR - h of the centre has every lattice point within h in
  // the ball, so phi(x) is the full lattice sum >= lattice_sum_min >= level; a ray meets that
  // ball in a chord longer than the march step h/8 when its distance p <= sqrt((R - h)^2 - (h/16)^2).
  const double surface_inner = std::sqrt(std::pow(kBallR - kH, 2) - std::pow(kH / 16, 2));
  // Outer surface bound: beyond kBallR + h every particle is farther than h (phi = 0) and than its
  // sphere's radius 1.24 r.
  const double surface_outer = kBallR + kH;
  // Outer coverage bound: Gaussian k gives a pixel alpha >= 1/255 only where
  // Q = d^T Sigma2D^-1 d <= 2 ln(255 o) (splat_alpha); Q >= (f/Z)^2 p_k^2 / lambda_max(Sigma2D) with
  // p_k the particle's distance from the ray, and lambda_max = r^2 (f/Z)^2 (1 + |u|^2) + 0.3 px^2
  // (EWA Jacobian, u its camera-frame x/z, y/z; the 0.3 px^2 dilation). 1e-3 for float rounding.
  double coverage_outer_reach = 0;
  for (const Vec3& x : opaque.position_m) {
    const Vec3 c = camera.world_to_camera_rotation * x + camera.world_to_camera_translation;
    const double u2 = (c.x() * c.x() + c.y() * c.y()) / (c.z() * c.z());
    const double metres_per_px = c.z() / camera.focal_x_px;
    const double q_limit = 2 * std::log(255 * kOpaque);
    coverage_outer_reach = std::max(
        coverage_outer_reach,
        std::sqrt(q_limit * (kR * kR * (1 + u2) + render::kDilationPx2 * metres_per_px * metres_per_px)));
  }
  const double coverage_outer = (kBallR + coverage_outer_reach) * (1 + 1e-3);
  // Inner coverage bound: a chord of length L inside the ball of radius kBallR - sqrt(3) r (inside
  // the union of the particles' cells) crosses more than L / (2 sqrt(3) r) cells, each with its
  // particle within sqrt(3) r of the ray. Such a Gaussian (Sigma = r^2 I) gives
  // alpha >= o exp(-3 kappa / 2), kappa = 1 + a^2 + b^2 of the ray's camera-frame slope: its image
  // offset is (f/Z) |P - Q| <= (f/Z) sqrt(kappa) p_k and lambda_min(Sigma2D) >= r^2 (f/Z)^2. The pixel
  // is covered once (1 - alpha_min)^N <= 1 - threshold.
  const double cells_ball = kBallR - std::sqrt(3.0) * kR;
  const double cell_diameter = 2 * std::sqrt(3.0) * kR;

  const std::vector<std::uint8_t> surface = render::fluid_silhouette(opaque, camera, field);
  const render::Image opaque_image = render::rasterize(opaque, camera, raster);
  const render::Image faint_image = render::rasterize(faint, camera, raster);
  const std::vector<std::uint8_t> covered = render::coverage_mask(opaque_image, kThreshold);
  const std::vector<std::uint8_t> faint_covered = render::coverage_mask(faint_image, kThreshold);

  Disc surface_disc, coverage_disc;
  std::size_t nominal_both = 0, nominal_either = 0;
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const std::size_t k = std::size_t(j) * kWidth + i;
      const ReferenceRay ray = reference_ray(camera, i, j);
      const double p = centre_distance(ray);
      const bool in_surface = surface[k] != 0, in_coverage = covered[k] != 0;
      if (p <= surface_inner) {
        ++surface_disc.required;
        surface_disc.missing += in_surface ? 0 : 1;
      }
      if (p > surface_outer) {
        ++surface_disc.forbidden;
        surface_disc.extra += in_surface ? 1 : 0;
      }
      const double kappa = 1 + ray.slope_sq;
      const double alpha_min = std::min(double(render::kMaxAlpha), kOpaque * std::exp(-1.5 * kappa));
      const double needed = std::ceil(std::log(1 - kThreshold) / std::log(1 - alpha_min));
      const double chord = p < cells_ball ? 2 * std::sqrt(cells_ball * cells_ball - p * p) : 0;
      if (chord > (needed - 1) * cell_diameter) {
        ++coverage_disc.required;
        coverage_disc.missing += in_coverage ? 0 : 1;
      }
      if (p > coverage_outer) {
        ++coverage_disc.forbidden;
        coverage_disc.extra += in_coverage ? 1 : 0;
      }
      // The nominal silhouette: the ball of the particles' cells, radius kBallR + r.
      const bool nominal = p <= kBallR + kR;
      nominal_both += nominal && in_surface ? 1 : 0;
      nominal_either += nominal || in_surface ? 1 : 0;
    }
  const char* derived = "derivation in docs/validation.md#fidelity_sphere: the mask lies between discs";
  r.at_most("surface.missing_inside_px", double(surface_disc.missing), 0, derived);
  r.at_most("surface.extra_outside_px", double(surface_disc.extra), 0, derived);
  r.at_most("opaque.coverage.missing_inside_px", double(coverage_disc.missing), 0, derived);
  r.at_most("opaque.coverage.extra_outside_px", double(coverage_disc.extra), 0, derived);
  r.report("surface.required_px", double(surface_disc.required), "pixels within the inner surface bound");
  r.report("surface.forbidden_px", double(surface_disc.forbidden), "pixels beyond the outer surface bound");
  r.report("opaque.coverage.required_px", double(coverage_disc.required), "pixels within the inner coverage bound");
  r.report("surface.iou_vs_nominal_disc", nominal_either ? double(nominal_both) / double(nominal_either) : 0,
           "against the disc of the cells' ball (radius 19 r + r)");

  // Faint: every alpha is at most o < 1/255, which the rasteriser skips: nothing is covered.
  std::size_t faint_px = 0;
  for (std::uint8_t c : faint_covered) faint_px += c;
  r.at_most("faint.covered_px", double(faint_px), 0,
            "the rasteriser's rule: alpha below 1/255 is skipped, and o = 0.003 < 1/255");

  // What gsph run's fidelity.csv would read for this frame (reported: the figures are ratios of
  // the mask counts, tested in validation/render/fidelity_test.cpp).
  const render::FrameFidelity opaque_fidelity =
      render::measure_fidelity(opaque, camera, opaque_image, field, kThreshold, kR);
  r.report("opaque.iou", opaque_fidelity.masks.iou, "rendered coverage against the SPH surface");
  r.report("opaque.covered_outside_fraction", opaque_fidelity.masks.covered_outside_fraction, "");
  r.report("opaque.fluid_uncovered_fraction", opaque_fidelity.masks.fluid_uncovered_fraction, "");
  r.report("opaque.median_largest_axis_over_r", opaque_fidelity.shapes.median_largest_axis_over_r,
           "Sigma = r^2 I");
  return r;
}

}  // namespace gsph::validation
