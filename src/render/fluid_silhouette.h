// The fluid's own extent seen through a camera, per pixel: the pixels whose ray reaches the SPH
// surface, the level set of the kernel-summed volume fraction phi(x) = sum_j V_j W(x - x_j) (V_j =
// m_j / rho0, the particle's water), or passes through a particle's own volume as a sphere (a lone
// droplet's phi peaks at V W(0) = 0.32 < 1/2 for the cubic spline at h = 4r, yet it is water).
// The reference that rendered coverage is compared with (render/fidelity.h, docs/validation.md#fidelity_sphere).
#pragma once
#include <cstdint>
#include <vector>

#include "core/particle_set.h"
#include "render/camera.h"
#include "sph/kernels.h"

namespace gsph::render {

// What the volume fraction needs of the fluid: its kernel and rest density.
struct FluidVolumeField {
  sph::KernelType kernel = sph::KernelType::cubic_spline;
  double support_radius_m = 0.02;
  double rest_density_kg_m3 = 1000;
  double level = 0.5;  // phi on the surface: half of the lattice's phi = 1 (the particles' cells)
};

// The ray through the centre of pixel (i, j) (row 0 at the top), as the rasteriser evaluates that
// pixel: image point (i + 1/2, j + 1/2); origin at the camera centre, direction of unit view depth
// (its camera-frame z is 1), so that origin + z direction lies at view depth z.
struct PixelRay {
  Vec3 origin_m;
  Vec3 direction;
};
PixelRay pixel_ray(const Camera& camera, int i, int j);

// [height][width] 1 where the pixel's ray, beyond the rasteriser's near plane (view depth 0.2 m),
// meets phi >= level (sampled every support/8 along the ray) or a particle's sphere of radius
// (3 V / 4 pi)^(1/3) (exactly). Deterministic for any thread count.
std::vector<std::uint8_t> fluid_silhouette(const ParticleSet& fluid, const Camera& camera,
                                           const FluidVolumeField& field);

// phi at one point by a direct sum over every particle (for checks).
double volume_fraction_at(const ParticleSet& fluid, const FluidVolumeField& field, const Vec3& x_m);

}  // namespace gsph::render
