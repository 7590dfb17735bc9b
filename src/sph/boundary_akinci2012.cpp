#include "sph/boundary_akinci2012.h"

#include <array>
#include <cmath>

#include "core/errors.h"

namespace gsph::sph {

namespace {

// Lattice coordinates along one axis: `inner` points from lo + r in steps of 2r up to hi - r, and
// `layers` points beyond each end (outside the interval). Flags mark the outside points.
struct AxisSamples {
  std::vector<double> coordinate;
  std::vector<bool> outside;
};

AxisSamples axis_samples(double lo, double hi, double r, int layers, double gap, bool with_outside) {
  AxisSamples a;
  const double spacing = 2 * r;
  if (with_outside)
    for (int k = layers - 1; k >= 0; --k) {
      a.coordinate.push_back(lo - r - gap - k * spacing);
      a.outside.push_back(true);
    }
  // 1e-9 spacing of slack so that an interval of exactly n spacings gets n points.
  // Inside a solid box the lattice is inset by the gap at both ends.
  const double inset = with_outside ? 0.0 : gap;
  const long n_inner = static_cast<long>(std::floor((hi - lo - 2 * inset) / spacing + 1e-9));
  for (long k = 0; k < n_inner; ++k) {
    a.coordinate.push_back(lo + inset + r + k * spacing);
    a.outside.push_back(false);
  }
  if (with_outside)
    for (int k = 0; k < layers; ++k) {
      a.coordinate.push_back(hi + r + gap + k * spacing);
      a.outside.push_back(true);
    }
  return a;
}

}  // namespace

void sample_container_walls(BoundaryParticles& boundary, const Vec3& box_min_m,
                            const Vec3& box_max_m, double particle_radius_m,
                            const AkinciBoundarySettings& settings) {
  const double gap = settings.wall_gap_spacings * 2 * particle_radius_m;
  std::array<AxisSamples, 3> axes;
  for (int d = 0; d < 3; ++d)
    axes[d] = axis_samples(box_min_m[d], box_max_m[d], particle_radius_m, settings.layers, gap, true);
  for (std::size_t c = 0; c < axes[2].coordinate.size(); ++c)
    for (std::size_t b = 0; b < axes[1].coordinate.size(); ++b)
      for (std::size_t a = 0; a < axes[0].coordinate.size(); ++a) {
        if (!(axes[0].outside[a] || axes[1].outside[b] || axes[2].outside[c])) continue;
        boundary.position_m.emplace_back(axes[0].coordinate[a], axes[1].coordinate[b],
                                         axes[2].coordinate[c]);
      }
}

void sample_solid_box(BoundaryParticles& boundary, const Vec3& box_min_m, const Vec3& box_max_m,
                      double particle_radius_m, const AkinciBoundarySettings& settings) {
  const double gap = settings.wall_gap_spacings * 2 * particle_radius_m;
  const int layers = settings.layers;
  std::array<AxisSamples, 3> axes;
  for (int d = 0; d < 3; ++d)
    axes[d] = axis_samples(box_min_m[d], box_max_m[d], particle_radius_m, layers, gap, false);
  auto in_shell = [&](const AxisSamples& axis, std::size_t k) {
    const long n = static_cast<long>(axis.coordinate.size());
    const long index = static_cast<long>(k);
    return index < layers || index >= n - layers;
  };
  for (std::size_t c = 0; c < axes[2].coordinate.size(); ++c)
    for (std::size_t b = 0; b < axes[1].coordinate.size(); ++b)
      for (std::size_t a = 0; a < axes[0].coordinate.size(); ++a) {
        if (!(in_shell(axes[0], a) || in_shell(axes[1], b) || in_shell(axes[2], c))) continue;
        boundary.position_m.emplace_back(axes[0].coordinate[a], axes[1].coordinate[b],
                                         axes[2].coordinate[c]);
      }
}

// sum_k W(|x_k|) over the points x_k = 2r (i, j, k) of the infinite lattice (Akinci 2012 Eq. 4's
// sum for a particle inside a fully sampled region).
double full_lattice_kernel_sum(const Kernel& kernel, double particle_radius_m) {
  const double spacing = 2 * particle_radius_m;
  const int reach = int(std::ceil(kernel.support_radius_m() / spacing));
  double sum = 0;
  for (int k = -reach; k <= reach; ++k)
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) sum += kernel.value(spacing * Vec3(i, j, k).norm());
  return sum;
}

void finalize_boundary(BoundaryParticles& boundary, const Kernel& kernel,
                       double rest_density_kg_m3, BoundaryVolume volume,
                       double particle_radius_m) {
  const double h = kernel.support_radius_m();
  boundary.grid.build(boundary.position_m, h);
  boundary.grid.mark_occupied_blocks();  // static: most fluid particles are far from every wall
  if (volume == BoundaryVolume::full_lattice) {
    GSPH_CHECK(particle_radius_m > 0, "the full-lattice volume needs the lattice spacing 2r");
    const double psi = 1.0 / full_lattice_kernel_sum(kernel, particle_radius_m);
    boundary.volume_m3.assign(boundary.size(), psi);
    boundary.mass_kg.assign(boundary.size(), rest_density_kg_m3 * psi);
    return;
  }
  const NeighborList list =
      find_neighbors(boundary.grid, boundary.position_m, boundary.position_m, h, false);
  const std::size_t n = boundary.size();
  boundary.volume_m3.resize(n);
  boundary.mass_kg.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < n; ++b) {
    double sum_w = 0;  // includes W(0) of b itself: b is in its own list (exclude_same_index false)
    for_each_neighbor(static_cast<Index>(b), list, [&](Index k) {
      sum_w += kernel.value((boundary.position_m[b] - boundary.position_m[k]).norm());
    });
    GSPH_CHECK(sum_w > 0, "the self term W(0) > 0 makes every sum positive");
    boundary.volume_m3[b] = 1.0 / sum_w;  // Akinci 2012 Eq. 4
    boundary.mass_kg[b] = rest_density_kg_m3 * boundary.volume_m3[b];
  }
}

}  // namespace gsph::sph
