#include "gaussian/filling.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "gaussian/centered_lattice.h"
#include "gaussian/point_kd_tree.h"
#include "gaussian/prepare.h"
#include "gaussian/smoothed_opacity.h"
#include "gaussian/solid_interior.h"

namespace gsph::gaussian {

namespace {

// The paper's rule: every node of the 4r grid inside the bounding box whose smoothed opacity
// exceeds the threshold is a seed.
std::vector<Vec3> paper_seeds(const PointKdTree& surface, std::span<const double> opacity,
                              const Vec3& lo, const Vec3& hi, double grid_spacing_m,
                              double threshold, const SmoothedOpacityParameters& field,
                              FillReport& report) {
  const CenteredLattice grid = lattice_over_box(lo, hi, grid_spacing_m, 0);
  std::vector<Vec3> nodes(grid.point_count());
  for (std::size_t n = 0; n < nodes.size(); ++n) nodes[n] = grid.point(n);
  const std::vector<double> d = smoothed_opacity(surface, opacity, nodes, field);
  std::vector<Vec3> seeds;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (d[n] > threshold) seeds.push_back(nodes[n]);
  report.grid_nodes = nodes.size();
  report.band_nodes = seeds.size();
  return seeds;
}

}  // namespace

ParticleSet fill_scene(const ParticleSet& surface, const FillingSettings& settings,
                       double particle_radius_m, FillReport* report) {
  if (surface.size() == 0)
    throw InputError("", "filling", "a scene with at least one surface Gaussian", "none");
  GSPH_CHECK(particle_radius_m > 0, "particle radius > 0 (FluidSettings range)");
  const double r = particle_radius_m;
  const double lattice_spacing = 2.0 * r;  // docs/design.md#lattice: particle spacing 2r
  const double grid_spacing = settings.grid_spacing_factor * r;
  FillReport rep;
  rep.mode = settings.mode;
  rep.surface_input = surface.size();
  rep.grid_spacing_m = grid_spacing;
  Vec3 lo, hi;
  bounding_box(surface, lo, hi);

  std::vector<Vec3> seeds;
  std::vector<std::uint8_t> on_outer_surface;  // empty: every Gaussian counts as outer
  const PointKdTree tree(surface.position_m);
  if (settings.mode != FillMode::none) {
    SmoothedOpacityParameters field;
    field.k_neighbors = settings.k_neighbors;
    field.neighbor_radius_m = settings.neighbor_radius_scale * grid_spacing;
    field.sigma_m = settings.sigma_scale * r;
    if (settings.mode == FillMode::paper) {
      seeds = paper_seeds(tree, surface.opacity, lo, hi, grid_spacing, settings.opacity_threshold,
                          field, rep);
    } else {
      if (std::abs(grid_spacing / lattice_spacing - std::round(grid_spacing / lattice_spacing)) >
              1e-9 ||
          grid_spacing < lattice_spacing)
        throw InputError("", "filling.grid_spacing_factor",
                         "an even number (the grid spacing a multiple of the 2r lattice) in mode "
                         "solid",
                         std::to_string(settings.grid_spacing_factor));
      SolidInteriorParameters p;
      p.field = field;
      p.grid_spacing_m = grid_spacing;
      p.opacity_threshold = settings.opacity_threshold;
      p.lattice_spacing_m = lattice_spacing;
      p.margin_m = settings.margin_factor * r;
      SolidInteriorSeeds solid =
          solid_interior_seeds(tree, surface.opacity, surface.covariance_m2, lo, hi, p);
      seeds = std::move(solid.positions);
      rep.grid_nodes = solid.grid_nodes;
      rep.band_nodes = solid.band_nodes;
      rep.exterior_nodes = solid.exterior_nodes;
      rep.enclosed_nodes = solid.enclosed_nodes;
      rep.buried_dropped = solid.buried_gaussians;
      rep.sealing_distance_m = solid.sealing_distance_m;
      on_outer_surface = std::move(solid.on_outer_surface);
    }
  }

  // Solid mode replaces buried Gaussians by seeds; the outer ones are subsampled.
  ParticleSet outer;
  outer.sh_degree = surface.sh_degree;
  for (std::size_t n = 0; n < surface.size(); ++n)
    if (on_outer_surface.empty() || on_outer_surface[n]) outer.append_from(surface, n);
  std::vector<Index> kept;
  switch (settings.subsampling) {
    case SurfaceSubsampling::none:
      kept.resize(outer.size());
      for (std::size_t n = 0; n < kept.size(); ++n) kept[n] = Index(n);
      break;
    case SurfaceSubsampling::voxel:
      kept = keep_most_opaque_per_cell(outer, lattice_over_box(lo, hi, lattice_spacing, 0));
      break;
    case SurfaceSubsampling::random_fraction:
      kept = keep_random_fraction(outer.size(), settings.keep_fraction,
                                  std::uint64_t(settings.seed));
      break;
  }
  ParticleSet out;
  out.sh_degree = surface.sh_degree;
  for (Index n : kept) out.append_from(outer, n);
  for (std::size_t n = 0; n < out.size(); ++n) out.seeded[n] = 0;
  rep.surface_kept = out.size();

  // Seeds copy SH colour and opacity from their nearest surface Gaussian (the paper), or take the
  // opacity-weighted mean of the nearest outer ones (seed_appearance).
  Index next_id = 0;
  for (Index id : surface.id) next_id = std::max(next_id, Index(id + 1));
  const double r_iso = settings.isotropic_radius_factor * r;
  const std::size_t block = 3 * std::size_t(surface.sh_coefficients_per_channel());
  const std::size_t first = out.size();
  out.resize(first + seeds.size());
  std::vector<Index> source(seeds.size());
  const long n_seeds = long(seeds.size());
  // No outer Gaussian (every one buried): only the nearest rule has a source.
  const bool outer_mean = settings.seed_appearance == SeedAppearance::outer_mean && outer.size() > 0;
  const ParticleSet& appearance = outer_mean ? outer : surface;  // what `source` indexes
  if (!outer_mean) {
#pragma omp parallel for schedule(static)
    for (long s = 0; s < n_seeds; ++s) source[s] = tree.nearest_one(seeds[s]).index;
  } else if (n_seeds > 0) {
    const PointKdTree outer_tree(outer.position_m);
    const std::size_t k = std::size_t(settings.k_neighbors);
#pragma omp parallel for schedule(static)
    for (long s = 0; s < n_seeds; ++s) {
      std::vector<Neighbor> near;
      outer_tree.nearest(seeds[s], k, near);
      const std::size_t i = first + std::size_t(s);
      std::vector<double> mean(block, 0.0);
      double weight = 0, weighted_opacity = 0;
      for (const Neighbor& n : near) {
        const double o = outer.opacity[n.index];
        weight += o;
        weighted_opacity += o * o;
        for (std::size_t c = 0; c < block; ++c) mean[c] += o * outer.sh_coefficients[n.index * block + c];
      }
      // Opacities are > 0.02 after preparation's cull; guard a scene that kept zeros.
      if (!(weight > 0)) weight = 1;
      out.opacity[i] = weighted_opacity / weight;
      for (std::size_t c = 0; c < block; ++c) out.sh_coefficients[i * block + c] = float(mean[c] / weight);
      source[s] = near.front().index;  // its F, below
    }
  }
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const std::size_t i = first + s;
    out.position_m[i] = seeds[s];
    out.covariance_m2[i] = r_iso * r_iso * Mat3::Identity();  // Sigma0 = r_iso^2 I (the paper)
    if (!outer_mean) {
      out.opacity[i] = surface.opacity[source[s]];
      std::copy_n(surface.sh_coefficients.begin() + source[s] * block, block,
                  out.sh_coefficients.begin() + i * block);
    }
    if (!appearance.deformation.empty()) out.deformation[i] = appearance.deformation[source[s]];
    out.id[i] = next_id + Index(s);
    out.seeded[i] = 1;
  }
  rep.seeded = seeds.size();
  if (report != nullptr) *report = rep;
  return out;
}

}  // namespace gsph::gaussian
