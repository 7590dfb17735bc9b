#include "gaussian/solid_interior.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/errors.h"
#include "gaussian/centered_lattice.h"
#include "gaussian/exterior_flood_fill.h"

namespace gsph::gaussian {

namespace {

// Outward unit normal of every surface Gaussian. Its direction: the Gaussian's shortest axis when
// it is flat (trained surface Gaussians mostly are; the axis is then the surface normal), else
// the mean direction to its nearest exterior-front nodes (exterior nodes next to the band). Its
// sign: towards those nodes, which lie on the outer side of the band.
std::vector<Vec3> outward_normals(const PointKdTree& surface, std::span<const Mat3> covariance_m2,
                                  const PointKdTree& front) {
  constexpr std::size_t kFrontNodes = 8;
  constexpr double kFlatVarianceRatio = 0.25;  // shortest / middle std-dev <= 0.5: "flat"
  std::vector<Vec3> outward(surface.size(), Vec3::Zero());
  if (front.size() == 0) return outward;
  const long n = static_cast<long>(surface.size());
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long s = 0; s < n; ++s) {
      const Vec3& p = surface.point(Index(s));
      front.nearest(p, kFrontNodes, near);
      Vec3 towards_front = Vec3::Zero();
      for (const Neighbor& nb : near) {
        const Vec3 d = front.point(nb.index) - p;
        if (d.norm() > 0) towards_front += d.normalized();
      }
      if (towards_front.norm() == 0) continue;
      towards_front.normalize();
      const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance_m2[s]);  // ascending eigenvalues
      const Vec3 values = eigen.eigenvalues();
      if (values[0] <= kFlatVarianceRatio * values[1]) {
        const Vec3 axis = eigen.eigenvectors().col(0);
        outward[s] = axis.dot(towards_front) >= 0 ? axis : Vec3(-axis);
      } else {
        outward[s] = towards_front;
      }
    }
  }
  return outward;
}

}  // namespace

SolidInteriorSeeds solid_interior_seeds(const PointKdTree& surface, std::span<const double> opacity,
                                        std::span<const Mat3> covariance_m2,
                                        const Vec3& box_min_m, const Vec3& box_max_m,
                                        const SolidInteriorParameters& parameters) {
  const double ratio = parameters.grid_spacing_m / parameters.lattice_spacing_m;
  const int lattice_per_node = int(std::lround(ratio));
  GSPH_CHECK(lattice_per_node >= 1 && std::abs(ratio - lattice_per_node) < 1e-9,
             "the opacity-grid spacing must be a whole multiple of the seed-lattice spacing");
  SolidInteriorSeeds out;
  const int padding =
      int(std::ceil(parameters.field.neighbor_radius_m / parameters.grid_spacing_m)) + 2;
  const CenteredLattice grid =
      lattice_over_box(box_min_m, box_max_m, parameters.grid_spacing_m, padding);
  out.grid_nodes = grid.point_count();

  std::vector<Vec3> nodes(grid.point_count());
  for (std::size_t n = 0; n < nodes.size(); ++n) nodes[n] = grid.point(n);
  const std::vector<double> field = smoothed_opacity(surface, opacity, nodes, parameters.field);
  std::vector<std::uint8_t> band(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    band[n] = field[n] > parameters.opacity_threshold ? 1 : 0;
    out.band_nodes += band[n];
  }
  const std::vector<NodeRegion> region = classify_nodes(grid, band);

  std::vector<Vec3> front_nodes;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (region[n] == NodeRegion::exterior) ++out.exterior_nodes;
    if (region[n] == NodeRegion::enclosed) ++out.enclosed_nodes;
    if (region[n] != NodeRegion::exterior) continue;
    const auto [i, j, k] = grid.indices(n);
    bool touches_band = false;
    for (int a = 0; a < 3; ++a)
      for (int s = -1; s <= 1; s += 2) {
        std::array<int, 3> m{i, j, k};
        m[a] += s;
        touches_band = touches_band || (grid.contains(m[0], m[1], m[2]) &&
                                        region[grid.linear(m[0], m[1], m[2])] != NodeRegion::exterior);
      }
    if (touches_band) front_nodes.push_back(nodes[n]);
  }
  const PointKdTree front(front_nodes);
  const std::vector<Vec3> all_outward = outward_normals(surface, covariance_m2, front);

  // Buried Gaussians (farther from the exterior than the band reaches) would bound the seeds
  // from inside with meaningless normals: only the outer ones take part in the depth test.
  const double outer_reach =
      parameters.field.neighbor_radius_m + std::sqrt(3.0) * parameters.grid_spacing_m;
  out.on_outer_surface.assign(surface.size(), 1);
  std::vector<Vec3> outer_points, outward;
  for (std::size_t g = 0; g < surface.size(); ++g) {
    const Vec3& p = surface.point(Index(g));
    if (front.size() > 0 && front.nearest_one(p).distance_sq_m2 > outer_reach * outer_reach) {
      out.on_outer_surface[g] = 0;
      ++out.buried_gaussians;
      continue;
    }
    outer_points.push_back(p);
    outward.push_back(all_outward[g]);
  }
  const PointKdTree outer(outer_points);

  // The seed lattice over the same block; its point (a, b, c) belongs to the coarse node nearest
  // to it (odd indices lie on a cell face: rounded up, the same way everywhere).
  CenteredLattice lattice = grid;
  lattice.spacing_m = parameters.lattice_spacing_m;
  for (int a = 0; a < 3; ++a) {
    lattice.lower[a] = grid.lower[a] * lattice_per_node;
    lattice.upper[a] = grid.upper[a] * lattice_per_node;
  }
  auto node_of = [&](int l) {
    return int(std::floor((double(l) + 0.5 * lattice_per_node) / lattice_per_node));
  };
  const long count = static_cast<long>(lattice.point_count());
  std::vector<std::uint8_t> keep(std::size_t(count), 0);
  constexpr std::size_t kDepthNeighbors = 4;
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long n = 0; n < count; ++n) {
      const auto [a, b, c] = lattice.indices(std::size_t(n));
      const int i = node_of(a), j = node_of(b), k = node_of(c);
      if (!grid.contains(i, j, k) || region[grid.linear(i, j, k)] == NodeRegion::exterior) continue;
      const Vec3 x = lattice.point(a, b, c);
      // Outside the surface's bounding box a point is outside the surface, whatever the normals say.
      if ((x.array() < box_min_m.array()).any() || (x.array() > box_max_m.array()).any()) continue;
      // Depth behind the tangent planes of the nearest Gaussians; the smallest counts, so that a
      // point beside an edge is judged by the face it is outside of.
      outer.nearest(x, kDepthNeighbors, near);
      double depth = near.empty() ? 0.0 : std::numeric_limits<double>::infinity();
      for (const Neighbor& nb : near)
        depth = std::min(depth, -(x - outer.point(nb.index)).dot(outward[nb.index]));
      keep[std::size_t(n)] = depth >= parameters.margin_m ? 1 : 0;
    }
  }
  for (long n = 0; n < count; ++n)
    if (keep[std::size_t(n)]) out.positions.push_back(lattice.point(std::size_t(n)));
  return out;
}

}  // namespace gsph::gaussian
