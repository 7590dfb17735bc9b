// What you see is what you simulate, measured: for one frame and camera, the rendered coverage
// (accumulated opacity 1 - T >= a threshold) against the fluid's own silhouette through the same
// camera (render/fluid_silhouette.h), and the Gaussians' shape statistics. docs/validation.md#fidelity_sphere
// checks it on a sphere of particles, whose silhouette is known in closed form.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "gaussian/shape_statistics.h"
#include "render/camera.h"
#include "render/fluid_silhouette.h"
#include "render/image.h"

namespace gsph::render {

// The "render.fidelity" section of a case file: gsph run writes DIR/fidelity.csv, one row per PNG
// frame, measured on that frame's image.
struct FidelitySettings {
  bool enabled = false;
  // A pixel is covered when the Gaussians' accumulated opacity reaches this: half the light
  // from behind is blocked, the pixel reads as the Gaussians' colour rather than the background.
  double coverage_threshold = 0.5;
  // phi on the fluid's surface (fluid_silhouette.h): 1/2, halfway between inside (1) and outside.
  double surface_level = 0.5;
};

template <class V>
void visit_fields(V& v, FidelitySettings& s) {
  v.boolean("enabled", s.enabled, "write fidelity.csv: rendered coverage against the SPH surface per PNG frame");
  v.number("coverage_threshold", s.coverage_threshold, Range::open(0, 1), "accumulated opacity of a covered pixel");
  v.number("surface_level", s.surface_level, Range::open(0, 1), "volume fraction on the fluid's surface");
}

// Pixel counts of the two masks and the figures derived from them. Defined as 0 where the
// denominator is empty (nothing covered: nothing covered outside), IoU as 1 when both are empty.
struct MaskComparison {
  std::size_t covered_px = 0;
  std::size_t fluid_px = 0;
  std::size_t both_px = 0;
  double iou = 1;                    // |C and F| / |C or F|
  double covered_outside_fraction = 0;  // |C \ F| / |C|: spikes, blobs, needles beyond the fluid
  double fluid_uncovered_fraction = 0;  // |F \ C| / |F|: holes
};
MaskComparison compare_masks(std::span<const std::uint8_t> covered, std::span<const std::uint8_t> fluid);

// 1 where image.alpha >= threshold.
std::vector<std::uint8_t> coverage_mask(const Image& image, double threshold);

struct FrameFidelity {
  int width_px = 0, height_px = 0;
  MaskComparison masks;
  gaussian::ShapeStatistics shapes;
};

// `image` is the frame rendered from `fluid` with `camera`; `field` carries the surface level.
FrameFidelity measure_fidelity(const ParticleSet& fluid, const Camera& camera, const Image& image,
                               const FluidVolumeField& field, double coverage_threshold,
                               double particle_radius_m);

}  // namespace gsph::render
