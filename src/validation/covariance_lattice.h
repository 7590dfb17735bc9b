// Shared setup of the kinematic covariance cases (docs/validation.md#covariance_shear): a cubic
// particle lattice moving with a prescribed linear velocity field v = L x (no dynamics), random
// anisotropic initial covariances, the exact answer Sigma(t) = F Sigma0 F^T with F = exp(L t), and
// the error measures.
#pragma once
#include <vector>

#include "core/particle_set.h"
#include "gaussian/covariance_update.h"
#include "sph/kernels.h"
#include "sph/neighborhood.h"

namespace gsph::validation {

struct KinematicLattice {
  ParticleSet particles;       // x on the lattice, v = L x, V = m / rho = dx^3, random Sigma0
  std::vector<Mat3> initial;   // [n] Sigma0
  sph::Neighborhood neighbors; // fluid lists for the support radius
  std::vector<Index> interior; // particles whose whole support lies inside the lattice
  double spacing_m = 0;
  double support_radius_m = 0;
};

// per_axis^3 particles of spacing dx = 1/64 m (exact in binary) centred on the origin; support
// radius support_in_spacings * dx (docs/design.md#lattice: h = 4r = 2 dx).
// Sigma0_i = R_i diag(s_i^2) R_i^T with s in [0.5, 2] dx and a random rotation (fixed seed).
KinematicLattice make_kinematic_lattice(int per_axis, double support_in_spacings,
                                        const Mat3& velocity_gradient_1_s, unsigned seed);

// Runs `steps` covariance updates of dt on the lattice with the SPH gradient of `settings`
// (the particles do not move: the gradient of a linear field is uniform, so the exact answer
// does not depend on where they are, and the plain form's lattice bias stays the lattice value).
gaussian::CovarianceUpdateReport run_sph_updates(KinematicLattice& lattice, int steps, double dt_s,
                                                 const gaussian::CovarianceSettings& settings,
                                                 sph::KernelType kernel);

// Runs `steps` updates with the analytic gradient L at every particle.
void run_analytic_updates(ParticleSet& particles, const Mat3& velocity_gradient_1_s, int steps,
                          double dt_s, const gaussian::CovarianceSettings& settings);

// max over `which` (all if empty) of |Sigma_i - F Sigma0_i F^T|_F / |F Sigma0_i F^T|_F.
double max_relative_error(const std::vector<Mat3>& covariances, const std::vector<Mat3>& initial,
                          const Mat3& deformation, const std::vector<Index>& which);

// F = exp(L t) (Eigen's matrix exponential, scaling and squaring with Pade approximants).
Mat3 exact_deformation(const Mat3& velocity_gradient_1_s, double t_s);

}  // namespace gsph::validation
