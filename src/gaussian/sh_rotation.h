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

// Turns the SH of one Gaussian by `rotation` R in place: afterwards its colour along every d is
// what it was along R^T d (the colour sh_to_color_with_flow shows for F = R), so that a file
// without a deformation shows the turned Gaussian. `coeffs` is [(degree+1)^2][3] (ParticleSet
// layout); each band turns within itself and the DC term stays as it is.
void rotate_sh_coefficients(int degree, float* coeffs, const Mat3& rotation);

// Writes the rotation of every Gaussian's deformation into its SH (rotate_sh_coefficients with
// rotation_of_deformation) and clears the deformation: the set then shows the same colours to
// a renderer or a file that knows no deformation. No deformation: nothing to do.
void bake_deformation_rotation_into_sh(ParticleSet& particles);

}  // namespace gsph::gaussian
