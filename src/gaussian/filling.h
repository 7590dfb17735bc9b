// Internal filling: turns a surface-biased trained 3DGS scene into an SPH-ready Gaussian set
// (the paper, "Uniform Internal Filling"): subsampled surface Gaussians plus seeded interior
// particles with isotropic Sigma0 = r_iso^2 I that copy SH colour and opacity from their nearest
// surface Gaussian.
#pragma once
#include <cstdint>
#include <string>

#include "core/enum_names.h"
#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "gaussian/surface_subsampling.h"

namespace gsph::gaussian {

// none: the subsampled surface only. paper: seeds at the nodes of the 4r grid over the bounding box
// where the smoothed opacity exceeds the threshold, exactly the paper's rule (a shell around the
// opaque surface, as thick as the neighbour radius on both sides). solid: the same field marks the
// surface band, a flood fill from the grid border finds the exterior, and the enclosed region is
// seeded on the 2r SPH lattice, at least `margin_factor * r` inside the surface Gaussians.
enum class FillMode { none, paper, solid };

inline constexpr EnumName<FillMode> kFillModeNames[] = {
    {"none", FillMode::none}, {"paper", FillMode::paper}, {"solid", FillMode::solid}};

// What a seed copies its SH colour and opacity from. nearest: the nearest input Gaussian, buried
// ones included (the paper's rule as written; a buried Gaussian was never seen in training and
// is often dark or faint). outer_mean: the opacity-weighted mean of the k_neighbors nearest outer
// Gaussians (solid mode's outer surface; every Gaussian in the other modes): the colour and
// opacity the trained render shows there.
enum class SeedAppearance { nearest, outer_mean };

struct FillingSettings {
  FillMode mode = FillMode::solid;
  double grid_spacing_factor = 4.0;    // opacity-grid spacing / r (the paper: 4r)
  int k_neighbors = 8;                 // the paper's k
  double neighbor_radius_scale = 3.0;  // neighbour radius / grid spacing (the paper: 3.0)
  double sigma_scale = 1.0;            // smoothing width sigma / r (the paper: 1.0)
  double opacity_threshold = 0.40;     // seed / band where the smoothed opacity exceeds it (paper)
  double margin_factor = 1.0;          // solid: least distance of a seed inside the surface, / r
  double isotropic_radius_factor = 1.0;  // r_iso / r of the seeds' Sigma0 = r_iso^2 I
  SurfaceSubsampling subsampling = SurfaceSubsampling::voxel;  // one per 2r cell, most opaque
  double keep_fraction = 0.4;          // random_fraction: share kept (the paper's code: 40 %)
  int seed = 0;                        // random_fraction: seed of the generator
  SeedAppearance seed_appearance = SeedAppearance::outer_mean;  // docs/findings/rendering_fidelity.md
};

template <class V>
void visit_fields(V& v, FillingSettings& s) {
  v.choice("mode", s.mode, kFillModeNames,
           "none | paper (the paper's rule: a shell) | solid (flood-filled interior)");
  v.number("grid_spacing_factor", s.grid_spacing_factor, Range::closed(1, 16), "x r");
  v.integer("k_neighbors", s.k_neighbors, Range::closed(1, 64), "nearest surface Gaussians");
  v.number("neighbor_radius_scale", s.neighbor_radius_scale, Range::positive(), "x grid spacing");
  v.number("sigma_scale", s.sigma_scale, Range::positive(), "x r");
  v.number("opacity_threshold", s.opacity_threshold, Range::open(0, 1), "smoothed opacity");
  v.number("margin_factor", s.margin_factor, Range::closed(0, 8), "x r");
  v.number("isotropic_radius_factor", s.isotropic_radius_factor, Range::positive(), "x r");
  v.choice("subsampling", s.subsampling,
           {{"none", SurfaceSubsampling::none},
            {"voxel", SurfaceSubsampling::voxel},
            {"random_fraction", SurfaceSubsampling::random_fraction}},
           "none | voxel (most opaque per 2r cell) | random_fraction (the paper's code)");
  v.number("keep_fraction", s.keep_fraction, Range::closed(0, 1), "share of surface Gaussians");
  v.integer("seed", s.seed, Range::closed(0, 2147483647), "random_fraction seed");
  v.choice("seed_appearance", s.seed_appearance,
           {{"nearest", SeedAppearance::nearest}, {"outer_mean", SeedAppearance::outer_mean}},
           "seeds' SH and opacity: nearest input Gaussian (the paper) | opacity-weighted mean of the "
           "k_neighbors nearest outer ones");
}

struct FillReport {
  FillMode mode = FillMode::solid;
  std::size_t surface_input = 0;  // surface Gaussians given
  std::size_t surface_kept = 0;   // after subsampling
  std::size_t seeded = 0;         // seeds added
  double grid_spacing_m = 0;
  std::size_t grid_nodes = 0;
  std::size_t band_nodes = 0;      // smoothed opacity above the threshold
  std::size_t exterior_nodes = 0;  // solid: reached by the flood fill
  std::size_t enclosed_nodes = 0;  // solid: neither band nor exterior (0: the band has a leak)
  std::size_t buried_dropped = 0;  // solid: trained Gaussians inside the volume, replaced by seeds
  double sealing_distance_m = 0;   // solid: lattice points this near a Gaussian stop the exterior
};

// The filled set: the kept surface Gaussians first (input order, trained Sigma, seeded = 0; in
// solid mode only those on the outer surface: buried ones are replaced by the seeds),
// then the seeds (lattice order, z slowest; seeded = 1, Sigma0 = r_iso^2 I, SH and opacity of the
// nearest input surface Gaussian, id = max input id + 1 + seed number). Velocity, mass and density
// are zero: the simulation sets them. Deterministic for any thread count.
// InputError if `surface` is empty.
ParticleSet fill_scene(const ParticleSet& surface, const FillingSettings& settings,
                       double particle_radius_m, FillReport* report = nullptr);

inline const char* fill_mode_name(FillMode mode) { return name_of(kFillModeNames, mode); }

}  // namespace gsph::gaussian
