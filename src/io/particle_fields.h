// Derived per-particle fields that the output formats share: the symmetric square root of the
// covariance (ParaView's Tensor Glyph scales ellipsoid axes by eigenvalues, so sqrt(Sigma) gives 1-sigma
// ellipsoids), the principal scale axes, the density error, and the display colour of the DC term.
#pragma once
#include <array>

#include "core/particle_set.h"

namespace gsph::io {

struct PrincipalAxes {
  Mat3 sqrt_covariance;           // symmetric, same eigenvectors, eigenvalues sqrt(lambda)
  std::array<Vec3, 3> axes;       // eigenvector k times sqrt(lambda_k), ascending lambda
};

// Sigma must be symmetric; negative round-off eigenvalues are treated as zero.
PrincipalAxes principal_axes(const Mat3& covariance);

// (rho - rho0) / rho0, unitless.
double density_error(double density_kg_m3, double rest_density_kg_m3);

// The view-independent colour of particle i: the degree-0 SH term, 0.5 + C0 * dc, clamped at 0
// (3DGS convention; the full view-dependent colour is the renderer's).
Vec3 base_colour(const ParticleSet& particles, std::size_t i);

}  // namespace gsph::io
