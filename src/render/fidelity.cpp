#include "render/fidelity.h"

#include "core/errors.h"

namespace gsph::render {

MaskComparison compare_masks(std::span<const std::uint8_t> covered, std::span<const std::uint8_t> fluid) {
  GSPH_CHECK(covered.size() == fluid.size(), "masks of one image");
  MaskComparison out;
  for (std::size_t k = 0; k < covered.size(); ++k) {
    const bool c = covered[k] != 0, f = fluid[k] != 0;
    out.covered_px += c ? 1 : 0;
    out.fluid_px += f ? 1 : 0;
    out.both_px += c && f ? 1 : 0;
  }
  const std::size_t either = out.covered_px + out.fluid_px - out.both_px;
  out.iou = either == 0 ? 1.0 : double(out.both_px) / double(either);
  out.covered_outside_fraction =
      out.covered_px == 0 ? 0.0 : double(out.covered_px - out.both_px) / double(out.covered_px);
  out.fluid_uncovered_fraction =
      out.fluid_px == 0 ? 0.0 : double(out.fluid_px - out.both_px) / double(out.fluid_px);
  return out;
}

std::vector<std::uint8_t> coverage_mask(const Image& image, double threshold) {
  std::vector<std::uint8_t> mask(image.alpha.size());
  for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = image.alpha[k] >= threshold ? 1 : 0;
  return mask;
}

FrameFidelity measure_fidelity(const ParticleSet& fluid, const Camera& camera, const Image& image,
                               const FluidVolumeField& field, double coverage_threshold,
                               double particle_radius_m) {
  GSPH_CHECK(image.width_px == camera.width_px && image.height_px == camera.height_px,
             "the image rendered with this camera");
  const std::vector<std::uint8_t> covered = coverage_mask(image, coverage_threshold);
  const std::vector<std::uint8_t> surface = fluid_silhouette(fluid, camera, field);
  FrameFidelity out;
  out.width_px = image.width_px;
  out.height_px = image.height_px;
  out.masks = compare_masks(covered, surface);
  out.shapes = gaussian::shape_statistics(fluid.covariance_m2, particle_radius_m);
  return out;
}

}  // namespace gsph::render
