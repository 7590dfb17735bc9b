// The fluid's silhouette by ray marching the SPH volume fraction (see fluid_silhouette.h).
#include "render/fluid_silhouette.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "core/errors.h"
#include "render/projection.h"

namespace gsph::render {

PixelRay pixel_ray(const Camera& camera, int i, int j) {
  const Vec3 in_camera((i + 0.5 - 0.5 * camera.width_px) / camera.focal_x_px,
                       (j + 0.5 - 0.5 * camera.height_px) / camera.focal_y_px, 1.0);
  return {camera.position_m(), camera.world_to_camera_rotation.transpose() * in_camera};
}

namespace {

constexpr std::int64_t kKeyOffset = std::int64_t(1) << 20;  // cell coordinates in (-2^20, 2^20)

using CellCoord = Eigen::Matrix<std::int64_t, 3, 1>;

std::uint64_t cell_key(const CellCoord& c) {
  return (std::uint64_t(c.x() + kKeyOffset) << 42) | (std::uint64_t(c.y() + kKeyOffset) << 21) |
         std::uint64_t(c.z() + kKeyOffset);
}

// The particles sorted into cubic cells of side h: a particle within h of a point lies in the
// point's cell or one of its 26 neighbours.
class CellLists {
 public:
  CellLists(const std::vector<Vec3>& x, double cell_m) : inverse_cell_(1.0 / cell_m) {
    std::vector<std::pair<std::uint64_t, Index>> keyed(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) keyed[i] = {cell_key(cell_of(x[i])), Index(i)};
    std::sort(keyed.begin(), keyed.end());
    order_.resize(x.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      order_[k] = keyed[k].second;
      if (k == 0 || keyed[k].first != keyed[k - 1].first) {
        ranges_.emplace(keyed[k].first, std::pair<std::uint32_t, std::uint32_t>(k, k));
      }
      ranges_[keyed[k].first].second = std::uint32_t(k + 1);
    }
    for (const auto& [key, range] : ranges_) {
      (void)range;
      const CellCoord c = coord_of(key);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) near_.emplace(cell_key(c + CellCoord(dx, dy, dz)), 0);
    }
  }

  CellCoord cell_of(const Vec3& p) const {
    return CellCoord(std::int64_t(std::floor(p.x() * inverse_cell_)),
                     std::int64_t(std::floor(p.y() * inverse_cell_)),
                     std::int64_t(std::floor(p.z() * inverse_cell_)));
  }
  bool near_particles(const CellCoord& c) const { return near_.count(cell_key(c)) != 0; }
  // Appends the particles of the 27 cells around c.
  void gather(const CellCoord& c, std::vector<Index>& out) const {
    out.clear();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = ranges_.find(cell_key(c + CellCoord(dx, dy, dz)));
          if (it == ranges_.end()) continue;
          for (std::uint32_t k = it->second.first; k < it->second.second; ++k) out.push_back(order_[k]);
        }
  }

 private:
  static CellCoord coord_of(std::uint64_t key) {
    const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return CellCoord(std::int64_t((key >> 42) & mask) - kKeyOffset,
                     std::int64_t((key >> 21) & mask) - kKeyOffset, std::int64_t(key & mask) - kKeyOffset);
  }
  double inverse_cell_;
  std::vector<Index> order_;
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> ranges_;
  std::unordered_map<std::uint64_t, char> near_;  // cells with a particle among their 27
};

// Depth interval [enter, leave] of the ray inside the box [lo, hi] (slab method); empty when
// enter > leave.
std::pair<double, double> box_interval(const PixelRay& ray, const Vec3& lo, const Vec3& hi) {
  double enter = -std::numeric_limits<double>::infinity();
  double leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (ray.direction[a] == 0) {
      if (ray.origin_m[a] < lo[a] || ray.origin_m[a] > hi[a]) return {1, 0};
      continue;
    }
    double t0 = (lo[a] - ray.origin_m[a]) / ray.direction[a];
    double t1 = (hi[a] - ray.origin_m[a]) / ray.direction[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return {enter, leave};
}

// Depth at which the ray leaves cell c (side `cell_m`).
double cell_exit_depth(const PixelRay& ray, const CellCoord& c, double cell_m) {
  double leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (ray.direction[a] == 0) continue;
    const double face = (double(c[a]) + (ray.direction[a] > 0 ? 1.0 : 0.0)) * cell_m;
    leave = std::min(leave, (face - ray.origin_m[a]) / ray.direction[a]);
  }
  return leave;
}

struct FieldParticles {
  const std::vector<Vec3>& x;
  std::vector<double> volume_m3;
  std::vector<double> sphere_radius_sq_m2;
};

}  // namespace

double volume_fraction_at(const ParticleSet& fluid, const FluidVolumeField& field, const Vec3& x_m) {
  const sph::Kernel kernel(field.kernel, field.support_radius_m);
  double phi = 0;
  for (std::size_t j = 0; j < fluid.size(); ++j) {
    const double d = (x_m - fluid.position_m[j]).norm();
    if (d < field.support_radius_m) phi += fluid.mass_kg[j] / field.rest_density_kg_m3 * kernel.value(d);
  }
  return phi;
}

std::vector<std::uint8_t> fluid_silhouette(const ParticleSet& fluid, const Camera& camera,
                                           const FluidVolumeField& field) {
  const int width = camera.width_px, height = camera.height_px;
  std::vector<std::uint8_t> mask(std::size_t(width) * height, 0);
  const std::size_t n = fluid.size();
  if (n == 0) return mask;
  GSPH_CHECK(fluid.mass_kg.size() == n, "the fluid's masses give its volumes");
  const double h = field.support_radius_m;
  const sph::Kernel kernel(field.kernel, h);
  FieldParticles particles{fluid.position_m, std::vector<double>(n), std::vector<double>(n)};
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t j = 0; j < n; ++j) {
    particles.volume_m3[j] = fluid.mass_kg[j] / field.rest_density_kg_m3;
    const double radius = std::cbrt(3.0 * particles.volume_m3[j] / (4.0 * std::numbers::pi));
    GSPH_CHECK(radius < h, "a particle's sphere lies within its support");
    particles.sphere_radius_sq_m2[j] = radius * radius;
    lo = lo.cwiseMin(fluid.position_m[j]);
    hi = hi.cwiseMax(fluid.position_m[j]);
  }
  lo.array() -= h;
  hi.array() += h;
  const CellLists cells(fluid.position_m, h);
  const double step_m = h / 8;  // the level set's curvature radius is of order h; a sheet is >= 2r thick
  const double h2 = h * h;

#pragma omp parallel
  {
    std::vector<Index> candidates;
#pragma omp for schedule(dynamic, 4)
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        const PixelRay ray = pixel_ray(camera, i, j);
        auto [enter, leave] = box_interval(ray, lo, hi);
        enter = std::max(enter, kNearPlaneM);
        if (!(enter <= leave)) continue;
        const double step_depth = step_m / ray.direction.norm();
        const Vec3 unit = ray.direction.normalized();
        bool hit = false;
        bool have_cell = false;
        CellCoord current = CellCoord::Zero();
        const long samples = long(std::floor((leave - enter) / step_depth));
        for (long k = 0; k <= samples && !hit; ++k) {
          const Vec3 p = ray.origin_m + (enter + double(k) * step_depth) * ray.direction;
          const CellCoord c = cells.cell_of(p);
          if (!have_cell || c != current) {
            have_cell = true;
            current = c;
            if (!cells.near_particles(c)) {
              // Nothing within h of any point of this cell: continue at the first sample beyond it.
              const double exit = cell_exit_depth(ray, c, h);
              k = std::max(k, long(std::floor((exit - enter) / step_depth)));  // ++k: always forward
              have_cell = false;
              continue;
            }
            cells.gather(c, candidates);
            // The particles' own spheres, exactly: closest approach of the ray beyond the near plane.
            for (Index k : candidates) {
              const Vec3 to = particles.x[k] - ray.origin_m;
              const double along = to.dot(unit);
              if (along / ray.direction.norm() <= kNearPlaneM) continue;  // its depth
              if (to.squaredNorm() - along * along <= particles.sphere_radius_sq_m2[k]) {
                hit = true;
                break;
              }
            }
            if (hit) break;
          }
          double phi = 0;
          for (Index k : candidates) {
            const double d2 = (p - particles.x[k]).squaredNorm();
            if (d2 < h2) phi += particles.volume_m3[k] * kernel.value(std::sqrt(d2));
          }
          hit = phi >= field.level;
        }
        if (hit) mask[std::size_t(j) * width + i] = 1;
      }
    }
  }
  return mask;
}

}  // namespace gsph::render
