// SPH estimate of the velocity gradient L_i = dv/dx at each particle, L_ab = dv_a / dx_b: the
// paper's plain form and a form corrected to be exact for linear velocity fields.
#pragma once
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "sph/kernels.h"
#include "sph/neighborhood.h"
#include "sph/pair_kernels.h"

namespace gsph::gaussian {

enum class VelocityGradientForm {
  plain,      // the paper: L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij
  corrected,  // L_i G_i^-1, exact for linear fields; plain where G_i is ill-conditioned
};

struct VelocityGradientSettings {
  VelocityGradientForm form = VelocityGradientForm::plain;  // the paper's formula
  // Smallest eigenvalue of G_i (dimensionless; G = I for a complete neighbourhood in the
  // continuum limit, 1.02 I on the h = 2 dx lattice, about 0.5 normal to a flat free surface)
  // for which the corrected form is used; below it the plain form is kept and counted.
  double min_correction_eigenvalue = 0.1;
};

struct VelocityGradients {
  std::vector<Mat3> gradient_1_s;  // [n] L_i (1/s), L_ab = dv_a/dx_b
  std::size_t correction_fallbacks = 0;  // corrected form requested but G_i ill-conditioned
};

// One gather over the fluid neighbour lists (self excluded, list order: deterministic for any
// thread count). Reads x, v, m, rho; V_j = m_j / rho_j. Boundary neighbours are not used: a wall
// acts like a free surface here, which the corrected form compensates where G_i stays invertible.
VelocityGradients compute_velocity_gradients(const ParticleSet& particles,
                                             const sph::NeighborList& fluid_neighbors,
                                             const sph::Kernel& kernel,
                                             const VelocityGradientSettings& settings);

// The plain gradient and the moment matrix of particle i:
// L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij (paper, "SPH discretization of grad v"),
// G_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij. For a linear field v = L x, v_j - v_i = L (x_j - x_i),
// so the plain L_i = L G_i and L_i G_i^-1 = L exactly. For a radial kernel grad_i W_ij is parallel
// to x_j - x_i, so G_i is symmetric and equals B_i = sum_j V_j grad_i W_ij (x) (x_j - x_i).
struct GradientAndMoment {
  Mat3 plain_gradient_1_s = Mat3::Zero();
  Mat3 moment = Mat3::Zero();  // G_i, symmetric, dimensionless
};
GradientAndMoment gradient_and_moment(const ParticleSet& particles,
                                      const sph::NeighborList& fluid_neighbors,
                                      const sph::Kernel& kernel, Index i);

// The same sums from the step's stored pair gradients grad_i W_ij (sph::PairKernels::fluid_grad_w,
// aligned with fluid_neighbors) instead of a second kernel evaluation; they are rounded to single
// precision (sph/pair_kernels.h), so L_i differs from gradient_and_moment's by at most 6e-8 of
// sum_j |V_j (v_j - v_i)| |grad_i W_ij|. volumes_m3: V_j = m_j / rho_j of every particle (taken
// once per step, not once per pair). The moment is summed only when with_moment (it reads x).
GradientAndMoment gradient_and_moment_from_pairs(const ParticleSet& particles,
                                                 std::span<const double> volumes_m3,
                                                 const sph::NeighborList& fluid_neighbors,
                                                 std::span<const sph::PairGradient> fluid_grad_w,
                                                 Index i, bool with_moment);

// V_j = m_j / rho_j of every particle, in a parallel pass.
void particle_volumes(const ParticleSet& particles, std::vector<double>& volumes_m3);

// L_i of the chosen form from particle i's sums: the plain L_i, or L_i G_i^-1 when G_i's smallest
// eigenvalue reaches min_correction_eigenvalue (fell_back otherwise).
struct ParticleVelocityGradient {
  Mat3 gradient_1_s;
  bool fell_back = false;  // corrected form requested, plain kept (G_i ill-conditioned)
};
ParticleVelocityGradient velocity_gradient_of(const GradientAndMoment& sums,
                                              const VelocityGradientSettings& settings);

}  // namespace gsph::gaussian
