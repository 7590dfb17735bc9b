#include "gaussian/solid_interior.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "core/errors.h"
#include "gaussian/centered_lattice.h"
#include "gaussian/exterior_flood_fill.h"

namespace gsph::gaussian {

namespace {

constexpr std::size_t kVisibleFromFront = 16;  // nearest Gaussians of a front point: outer

// Outward unit normal of each Gaussian at `points`. Its direction: the Gaussian's shortest axis
// when it is flat (trained surface Gaussians mostly are; the axis is then the surface normal) and
// within 45 degrees of the direction to the exterior (a trained Gaussian's axes can lie in the
// surface), else the mean direction to its nearest exterior-front nodes. Its sign: towards those
// nodes.
std::vector<Vec3> outward_normals(std::span<const Vec3> points, std::span<const Mat3> covariance_m2,
                                  const PointKdTree& front) {
  constexpr std::size_t kFrontNodes = 8;
  constexpr double kFlatVarianceRatio = 0.25;  // shortest / middle std-dev <= 0.5: "flat"
  const double kLeastAxisAgreement = std::cos(std::numbers::pi / 4);
  std::vector<Vec3> outward(points.size(), Vec3::Zero());
  if (front.size() == 0) return outward;
  const long n = static_cast<long>(points.size());
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long s = 0; s < n; ++s) {
      const Vec3& p = points[std::size_t(s)];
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
      const Vec3 axis = eigen.eigenvectors().col(0);
      if (values[0] <= kFlatVarianceRatio * values[1] &&
          std::abs(axis.dot(towards_front)) >= kLeastAxisAgreement) {
        outward[s] = axis.dot(towards_front) >= 0 ? axis : Vec3(-axis);
      } else {
        outward[s] = towards_front;
      }
    }
  }
  return outward;
}

// How near a Gaussian a lattice point is closed to the exterior fill. A sheet of samples at
// spacing s blocks the 6-connected fill on a lattice of spacing L if the distance is at least
// sqrt(L^2/4 + s^2/2); trained surfaces are sampled unevenly, so s is taken from their sparse
// parts: the 99th percentile over Gaussians of the distance to the 4th-nearest other Gaussian.
double sealing_distance(const PointKdTree& surface, double lattice_spacing_m) {
  constexpr std::size_t kGapNeighbor = 4;
  constexpr double kGapPercentile = 0.99;
  const long n = static_cast<long>(surface.size());
  if (n <= long(kGapNeighbor)) return lattice_spacing_m;
  std::vector<double> gap(std::size_t(n), 0.0);
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long g = 0; g < n; ++g) {
      surface.nearest(surface.point(Index(g)), kGapNeighbor + 1, near);  // itself first
      gap[std::size_t(g)] = std::sqrt(near.back().distance_sq_m2);
    }
  }
  const auto at = gap.begin() + long(kGapPercentile * double(n - 1));
  std::nth_element(gap.begin(), at, gap.end());
  return std::max(lattice_spacing_m, *at);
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

  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (region[n] == NodeRegion::exterior) ++out.exterior_nodes;
    if (region[n] == NodeRegion::enclosed) ++out.enclosed_nodes;
  }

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
  auto coarse_region = [&](std::size_t fine) {
    const auto [a, b, c] = lattice.indices(fine);
    const int i = node_of(a), j = node_of(b), k = node_of(c);
    return grid.contains(i, j, k) ? region[grid.linear(i, j, k)] : NodeRegion::exterior;
  };

  // The band is as thick as the neighbour radius, so trained Gaussians inside an object lie in
  // it too. The exterior is carried through the band on the seed lattice towards the Gaussians:
  // a lattice point is passable if no Gaussian lies within the sealing distance. Enclosed coarse
  // nodes stay closed, so a hole in the surface cannot flood the core.
  const double blocking_m = sealing_distance(surface, parameters.lattice_spacing_m);
  out.sealing_distance_m = blocking_m;
  const long count = static_cast<long>(lattice.point_count());
  std::vector<std::uint8_t> closed(std::size_t(count), 0);
#pragma omp parallel for schedule(static)
  for (long n = 0; n < count; ++n) {
    const NodeRegion coarse = coarse_region(std::size_t(n));
    if (coarse == NodeRegion::exterior) continue;
    closed[std::size_t(n)] =
        coarse == NodeRegion::enclosed ||
        surface.nearest_one(lattice.point(std::size_t(n))).distance_sq_m2 <= blocking_m * blocking_m;
  }
  const std::vector<NodeRegion> fine_region = classify_nodes(lattice, closed);
  std::vector<Vec3> front_nodes;  // exterior lattice points next to the inside
  for (std::size_t n = 0; n < fine_region.size(); ++n) {
    if (fine_region[n] != NodeRegion::exterior) continue;
    const auto [i, j, k] = lattice.indices(n);
    bool touches_inside = false;
    for (int a = 0; a < 3; ++a)
      for (int s = -1; s <= 1; s += 2) {
        std::array<int, 3> m{i, j, k};
        m[a] += s;
        touches_inside = touches_inside ||
                         (lattice.contains(m[0], m[1], m[2]) &&
                          fine_region[lattice.linear(m[0], m[1], m[2])] != NodeRegion::exterior);
      }
    if (touches_inside) front_nodes.push_back(lattice.point(n));
  }
  const PointKdTree front(front_nodes);

  // Buried Gaussians would bound the seeds from inside with meaningless normals: only the outer
  // ones take part in the depth test. Outer: among the nearest Gaussians of an exterior front
  // point. Seen from outside, the surface hides what lies behind it: a Gaussian a depth t behind
  // a surface sampled at density n, seen from a front point at distance d, is among the k nearest
  // only if t < sqrt(d^2 + k / (pi n)) - d.
  out.on_outer_surface.assign(surface.size(), front.size() > 0 ? 0 : 1);
  {
    std::vector<Neighbor> near;
    for (const Vec3& f : front_nodes) {
      surface.nearest(f, kVisibleFromFront, near);
      for (const Neighbor& nb : near) out.on_outer_surface[nb.index] = 1;
    }
  }
  for (std::uint8_t o : out.on_outer_surface) out.buried_gaussians += o ? 0 : 1;
  std::vector<Vec3> outer_points;
  std::vector<Mat3> outer_covariance_m2;
  for (std::size_t g = 0; g < surface.size(); ++g) {
    if (!out.on_outer_surface[g]) continue;
    outer_points.push_back(surface.point(Index(g)));
    outer_covariance_m2.push_back(covariance_m2[g]);
  }
  const std::vector<Vec3> outward = outward_normals(outer_points, outer_covariance_m2, front);
  const PointKdTree outer(outer_points);
  std::vector<double> outer_distance_from_front_m(outer_points.size(), 0.0);
  for (std::size_t g = 0; g < outer_points.size() && front.size() > 0; ++g)
    outer_distance_from_front_m[g] = std::sqrt(front.nearest_one(outer_points[g]).distance_sq_m2);

  std::vector<std::uint8_t> keep(std::size_t(count), 0);
  constexpr std::size_t kDepthNeighbors = 4;
#pragma omp parallel
  {
    std::vector<Neighbor> near;
#pragma omp for schedule(static)
    for (long n = 0; n < count; ++n) {
      if (fine_region[std::size_t(n)] == NodeRegion::exterior) continue;
      const Vec3 x = lattice.point(std::size_t(n));
      // Outside the surface's bounding box a point is outside the surface, whatever the normals say.
      if ((x.array() < box_min_m.array()).any() || (x.array() > box_max_m.array()).any()) continue;
      // Every Gaussian is farther than the sealing distance b from the exterior; the way out from
      // a point inside by the margin crosses the surface at most b / 2 from a Gaussian (a wider
      // gap would let the exterior in), so the point is at least b / 2 + margin from the
      // exterior, less the L / 4 of the front's lattice error (below).
      const double from_front_m = std::sqrt(front.nearest_one(x).distance_sq_m2);
      if (front.size() > 0 && from_front_m < 0.5 * blocking_m + parameters.margin_m -
                                                 0.25 * parameters.lattice_spacing_m)
        continue;
      // Depth behind the tangent planes of the nearest outer Gaussians; the smallest
      // counts, so that a point beside an edge is judged by the face it is outside of.
      outer.nearest(x, kDepthNeighbors, near);
      double depth = near.empty() ? 0.0 : std::numeric_limits<double>::infinity();
      for (const Neighbor& nb : near)
        depth = std::min(depth, -(x - outer.point(nb.index)).dot(outward[nb.index]));
      // Trained Gaussians' axes are poor normals: a point is also inside if it lies the margin
      // farther from the exterior than its nearest outer Gaussian does. The nearest front point
      // overestimates the distance to a plane front at d >= L by at most L^2 / (4 d) <= L / 4.
      const bool behind_nearest =
          !near.empty() && from_front_m - outer_distance_from_front_m[near.front().index] >=
                               parameters.margin_m + 0.25 * parameters.lattice_spacing_m;
      keep[std::size_t(n)] = depth >= parameters.margin_m || behind_nearest ? 1 : 0;
    }
  }
  for (long n = 0; n < count; ++n)
    if (keep[std::size_t(n)]) out.positions.push_back(lattice.point(std::size_t(n)));
  return out;
}

}  // namespace gsph::gaussian
