// Spherical harmonics that turn with the flow (as PhysGaussian rotates SH with the deformation):
// the rotation R of each particle's accumulated deformation F = R U (polar decomposition) carries
// its SH lobes, so the colour seen along direction d is the rest-frame SH evaluated along R^T d.
#pragma once
#include <Eigen/Dense>

#include "core/particle_set.h"
#include "core/types.h"

namespace gsph::gaussian {

// The rotation factor R of the polar decomposition F = R U (U symmetric positive semi-definite),
// from the SVD F = W S V^T as R = W V^T, with the sign of the last singular pair flipped when
// det F < 0 so that R is always a proper rotation (det R = +1).
Mat3 rotation_of_deformation(const Mat3& deformation);

// R^T d: the direction in the rest frame in which the SH were trained.
Vec3 rest_frame_direction(const Mat3& deformation, const Vec3& unit_direction);

// View-dependent colour of a Gaussian whose SH ride with the flow: sh_to_color (see
// spherical_harmonics.h) along R^T d. `coeffs` is [(degree+1)^2][3] (ParticleSet layout);
// `unit_direction` points from the camera centre to the Gaussian. F = identity gives sh_to_color.
Eigen::Vector3f sh_to_color_with_flow(int degree, const float* coeffs, const Mat3& deformation,
                                      const Vec3& unit_direction);

// Writes the rotation R of every Gaussian's deformation (rotation_of_deformation) into its SH and
// clears the deformation: afterwards the colour along every d is what sh_to_color_with_flow
// showed (the old SH along R^T d), to a renderer or a file that knows no deformation. Each SH band
// turns within itself; the DC term stays as it is. No deformation: nothing to do.
void bake_deformation_rotation_into_sh(ParticleSet& particles);

}  // namespace gsph::gaussian
