// Between the stored 3DGS view (GaussianCloud: logits, log scales, raw quaternions, channel-major
// SH) and the activated one in the particle set (covariance, opacity in [0, 1], SH coefficient-major),
// and writing any simulated frame as a 3DGS .ply. Particle i is Gaussian i.
#pragma once
#include <string>

#include "core/particle_set.h"
#include "io/ply_gaussians.h"

namespace gsph::io {

// Particle i = Gaussian i: position, covariance_m2 = R diag(exp(log_scale))^2 R^T with R from the
// normalised quaternion, opacity = sigmoid(logit), sh_coefficients[i][k][c] with k = 0 the DC term
// and k >= 1 from f_rest_{c (K-1) + k - 1}. Scene units are taken as metres. Velocity is zero;
// mass and density are zero too: the caller sets them from its particle spacing and rest density.
// Every quaternion must be non-zero (read_ply drops zero ones).
ParticleSet to_particle_set(const GaussianCloud& cloud);

// The inverse for writing: scale and rotation from the covariance (canonical: descending scales,
// w >= 0; see core/covariance.h), logit of the opacity (|logit| <= 30), SH reordered to
// channel-major. No normals. Values are rounded to float, as the format stores them.
GaussianCloud to_gaussian_cloud(const ParticleSet& particles);

// Writes the particle set (e.g. one simulated frame) as a 3DGS .ply, atomically.
void write_particles_ply(const std::string& path, const ParticleSet& particles,
                         PlyFormat format = PlyFormat::binary_little_endian);

}  // namespace gsph::io
