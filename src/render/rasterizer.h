// The CPU tile rasteriser: the forward pass of the 3DGS reference rasteriser (Kerbl et al. 2023):
// per-Gaussian projection and colour, binning into 16x16 tiles, front-to-back sort per tile, and
// alpha compositing per pixel. OpenMP over Gaussians and tiles; the image is bitwise the same for
// any thread count (each pixel is composited by one thread, in a fixed Gaussian order).
#pragma once
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "render/camera.h"
#include "render/color_correction.h"
#include "render/image.h"

namespace gsph::render {

struct RasterizeSettings {
  Eigen::Vector3f background = Eigen::Vector3f::Zero();  // display RGB; 3DGS's default is black
  ColorCorrectionSettings color_correction;              // default raw SH
};

// Per-Gaussian colour as the rasteriser uses it: SH of particles.sh_degree evaluated in the
// direction from the camera centre to the Gaussian (+0.5, clamped at 0), then colour correction.
// When the particles carry their accumulated deformation F (particles.deformation non-empty), the
// SH turn with the flow: evaluated along R^T d, R the rotation of F (gaussian/sh_rotation.h).
// [n] entries; used only where the Gaussian is visible, but computed for all.
std::vector<Eigen::Vector3f> view_dependent_colors(const ParticleSet& particles, const Camera& camera,
                                                   const ColorCorrectionSettings& correction);

// Renders position_m, covariance_m2, opacity and colour of every particle. `precomputed_colors`
// ([n], or empty) replaces the SH colour (and its correction) when given.
// final pixel = sum_i c_i alpha_i T_i + T_final * background; Image::alpha = 1 - T_final.
Image rasterize(const ParticleSet& particles, const Camera& camera, const RasterizeSettings& settings,
                std::span<const Eigen::Vector3f> precomputed_colors = {});

}  // namespace gsph::render
