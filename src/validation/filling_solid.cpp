#include "validation/filling_solid.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gaussian/point_kd_tree.h"
#include "gaussian/prepare.h"
#include "io/ply_convert.h"
#include "io/ply_reader.h"

namespace gsph::validation {

std::string donut_scene_path() { return std::string(GSPH_SCENES_DIR) + "/gshairlod_donut_fused.ply"; }

ShapeFillMetrics measure_shape_fill(const TestShape& shape, const ParticleSet& filled,
                                    double particle_radius_m, double margin_m) {
  const double r = particle_radius_m;
  ShapeFillMetrics m;
  m.analytic_count = shape.inset_volume_m3(margin_m) / std::pow(2 * r, 3);
  m.min_depth_over_r = std::numeric_limits<double>::infinity();
  const gaussian::PointKdTree surface(shape.surface.position_m);
  std::vector<Vec3> seeds;
  for (std::size_t i = 0; i < filled.size(); ++i) {
    if (!filled.seeded[i]) continue;
    const Vec3& x = filled.position_m[i];
    seeds.push_back(x);
    const double sd = shape.signed_distance_m(x);
    if (sd >= 0) ++m.seeds_outside;
    m.min_depth_over_r = std::min(m.min_depth_over_r, -sd / r);
    m.max_depth_outside_over_r = std::max(m.max_depth_outside_over_r, sd / r);
    m.max_seed_surface_distance_over_r =
        std::max(m.max_seed_surface_distance_over_r,
                 std::sqrt(surface.nearest_one(x).distance_sq_m2) / r);
  }
  m.seeds = seeds.size();
  // Lattice points well inside (depth >= margin + 2r) that have no seed on them.
  Vec3 lo, hi;
  gaussian::bounding_box(shape.surface, lo, hi);
  const Vec3 centre = 0.5 * (lo + hi);
  const gaussian::PointKdTree seed_tree(seeds);
  const Vec3 half = 0.5 * (hi - lo);
  for (int k = -int(half.z() / (2 * r)); k <= int(half.z() / (2 * r)); ++k)
    for (int j = -int(half.y() / (2 * r)); j <= int(half.y() / (2 * r)); ++j)
      for (int i = -int(half.x() / (2 * r)); i <= int(half.x() / (2 * r)); ++i) {
        const Vec3 x = centre + 2 * r * Vec3(i, j, k);
        if (-shape.signed_distance_m(x) < margin_m + 2 * r) continue;
        if (seeds.empty() || seed_tree.nearest_one(x).distance_sq_m2 > 1e-6 * r * r)
          ++m.missed_deep_points;
      }
  return m;
}

namespace {

// The donut's extent about its thin axis (through the bounding-box centre): radial [r_in, r_out]
// and axial [lo, hi] over all its Gaussians.
struct DonutEnvelope {
  Vec3 centre_m = Vec3::Zero();
  int axis = 2;
  double radial_min_m = std::numeric_limits<double>::infinity(), radial_max_m = 0;
  double axial_min_m = std::numeric_limits<double>::infinity();
  double axial_max_m = -std::numeric_limits<double>::infinity();

  double radial(const Vec3& x) const {
    Vec3 d = x - centre_m;
    d[axis] = 0;
    return d.norm();
  }
  bool contains(const Vec3& x) const {
    const double rho = radial(x), z = x[axis] - centre_m[axis];
    return rho >= radial_min_m && rho <= radial_max_m && z >= axial_min_m && z <= axial_max_m;
  }
  double elliptic_torus_volume_m3() const {  // Pappus: 2 pi R_centre x pi a b
    const double a = 0.5 * (radial_max_m - radial_min_m), b = 0.5 * (axial_max_m - axial_min_m);
    return 2 * std::numbers::pi * 0.5 * (radial_max_m + radial_min_m) * std::numbers::pi * a * b;
  }
};

DonutEnvelope donut_envelope(const ParticleSet& scene) {
  DonutEnvelope e;
  Vec3 lo, hi;
  gaussian::bounding_box(scene, lo, hi);
  e.centre_m = 0.5 * (lo + hi);
  (hi - lo).minCoeff(&e.axis);
  for (const Vec3& x : scene.position_m) {
    const double rho = e.radial(x), z = x[e.axis] - e.centre_m[e.axis];
    e.radial_min_m = std::min(e.radial_min_m, rho);
    e.radial_max_m = std::max(e.radial_max_m, rho);
    e.axial_min_m = std::min(e.axial_min_m, z);
    e.axial_max_m = std::max(e.axial_max_m, z);
  }
  return e;
}

bool bitwise_equal(const ParticleSet& a, const ParticleSet& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.position_m[i] != b.position_m[i] || a.covariance_m2[i] != b.covariance_m2[i] ||
        a.opacity[i] != b.opacity[i] || a.id[i] != b.id[i] || a.seeded[i] != b.seeded[i])
      return false;
  return a.sh_coefficients == b.sh_coefficients;
}

ParticleSet fill_with_threads(const ParticleSet& surface, const gaussian::FillingSettings& s,
                              double r, int threads, gaussian::FillReport* report) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  ParticleSet out = gaussian::fill_scene(surface, s, r, report);
  omp_set_num_threads(before);
  return out;
}

void check_shape(CaseResult& result, const TestShape& shape, double r) {
  const std::string p = shape.name + ".";
  gaussian::FillingSettings solid;
  gaussian::FillReport report;
  const ParticleSet one = fill_with_threads(shape.surface, solid, r, 1, &report);
  const ParticleSet two = fill_with_threads(shape.surface, solid, r, 2, nullptr);
  const double margin = solid.margin_factor * r;
  const ShapeFillMetrics m = measure_shape_fill(shape, one, r, margin);
  result.near(p + "solid_seeds_over_analytic", double(m.seeds) / m.analytic_count, 1.0, 0.03,
              "within 3 % of volume(shape shrunk by the margin r) / (2r)^3 "
              "(docs/validation.md#filling_solid)");
  result.at_most(p + "solid_seeds_outside_shape", double(m.seeds_outside), 0,
                 "seeds nothing outside the shape (analytic signed distance; "
                 "docs/validation.md#filling_solid)");
  result.at_most(p + "solid_missed_points_deeper_than_margin_plus_2r",
                 double(m.missed_deep_points), 0,
                 "every lattice point at least one spacing deeper than the margin is seeded");
  result.at_least(p + "solid_min_seed_depth_over_r", m.min_depth_over_r,
                  std::sqrt(solid.margin_factor * solid.margin_factor - 0.5),
                  "a seed is >= margin m = r from its nearest Gaussian; the foot of its depth "
                  "lies within s/sqrt(2) of that Gaussian (samples at spacing s = r): depth >= "
                  "sqrt(m^2 - s^2/2)");
  result.at_most(p + "solid_1_vs_2_threads_differ", bitwise_equal(one, two) ? 0 : 1, 0,
                 "docs/design.md#determinism: bitwise identical for any thread count");
  result.report(p + "surface_gaussians", double(shape.surface.size()), "generated");
  result.report(p + "surface_kept_voxel", double(report.surface_kept), "one per 2r cell");
  result.report(p + "solid_seeds", double(m.seeds), "measured");
  result.report(p + "analytic_count", m.analytic_count, "inset volume / (2r)^3");
  result.report(p + "enclosed_grid_nodes", double(report.enclosed_nodes), "flood fill");

  gaussian::FillingSettings paper;
  paper.mode = gaussian::FillMode::paper;
  const ParticleSet shell = gaussian::fill_scene(shape.surface, paper, r);
  const ShapeFillMetrics s = measure_shape_fill(shape, shell, r, margin);
  result.report(p + "paper_max_seed_to_surface_over_r", s.max_seed_surface_distance_over_r,
                "at most the paper's search radius 3.0 x 4r by its own rule (no surface Gaussian "
                "within it: no seed), so reported");
  result.report(p + "paper_seeds", double(s.seeds), "measured");
  double deepest = 0;
  for (std::size_t i = 0; i < shell.size(); ++i)
    if (shell.seeded[i]) deepest = std::max(deepest, -shape.signed_distance_m(shell.position_m[i]) / r);
  result.report(p + "paper_shell_deepest_seed_over_r", deepest, "measured: how far inside");
  result.report(p + "paper_shell_farthest_outside_over_r", s.max_depth_outside_over_r,
                "measured: how far outside");
  result.report(p + "paper_seeds_outside_shape", double(s.seeds_outside), "measured");
  result.report(p + "paper_missed_points_deeper_than_margin_plus_2r", double(s.missed_deep_points),
                "measured: the hollow interior");
}

}  // namespace

CaseResult run_filling_solid(const CaseOptions&) {
  CaseResult result;
  result.name = "filling_solid";
  // r chosen so that each shape is ~20 seed spacings across its thinnest part: lattice counting
  // error of a ball of radius 20 spacings is < 1 % (Gauss-circle-type bound ~ (spacing / R)^1.5).
  check_shape(result, sphere_shell(1.0, 0.025), 0.025);
  check_shape(result, torus_shell(1.0, 0.4, 0.02), 0.02);
  check_shape(result, box_shell(Vec3(0.8, 0.8, 0.8), 0.02), 0.02);

  const io::PlyReadResult read = io::read_ply(donut_scene_path());
  gaussian::PrepareReport prep;
  const ParticleSet scene =
      gaussian::prepare_scene(io::to_particle_set(read.cloud), gaussian::PrepareSettings{}, &prep);
  gaussian::FillReport fill;
  const double r = 0.005;  // the paper's r in the normalised (longest side 1) scene
  const ParticleSet filled = gaussian::fill_scene(scene, gaussian::FillingSettings{}, r, &fill);
  result.at_least("donut.solid_seeds", double(fill.seeded), 1,
                  "the real scene has an enclosed interior that the solid mode fills");
  const DonutEnvelope envelope = donut_envelope(scene);
  std::size_t in_hole = 0, beyond_extent = 0;
  for (std::size_t i = 0; i < filled.size(); ++i) {
    if (!filled.seeded[i]) continue;
    in_hole += envelope.radial(filled.position_m[i]) < envelope.radial_min_m ? 1 : 0;
    beyond_extent += envelope.contains(filled.position_m[i]) ? 0 : 1;
  }
  result.at_most("donut.seeds_in_the_hole", double(in_hole), 0,
                 "no seed nearer the thin axis than every Gaussian of the scene");
  result.report("donut.seeds_outside_annulus_x_slab", double(beyond_extent),
                "measured: seeds beyond the radial or axial extent of the scene's Gaussians");
  result.report("donut.seeded_volume_over_elliptic_torus",
                double(fill.seeded) * std::pow(2 * r, 3) / envelope.elliptic_torus_volume_m3(),
                "measured; the torus of elliptic section inscribed in that annulus x slab");
  result.report("donut.sealing_distance_over_r", fill.sealing_distance_m / r,
                "99th percentile of the 4th-nearest-Gaussian distance (at least 2r)");
  result.report("donut.gaussians_in_file", double(prep.input_count), "cases/scenes .ply");
  result.report("donut.dropped_opacity_below_0.02", double(prep.dropped_low_opacity), "prepare");
  result.report("donut.surface_kept_voxel", double(fill.surface_kept), "one per 2r cell");
  result.report("donut.band_nodes", double(fill.band_nodes), "4r grid, d > 0.40");
  result.report("donut.enclosed_nodes", double(fill.enclosed_nodes), "flood fill");
  result.report("donut.buried_gaussians_replaced", double(fill.buried_dropped),
                "trained Gaussians inside the volume, replaced by seeds");
  result.report("donut.total_particles", double(filled.size()), "surface kept + seeds");
  return result;
}

}  // namespace gsph::validation
