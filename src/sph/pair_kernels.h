// Kernel values and gradients of every neighbour pair of one step, computed once after the
// neighbour search: positions stay fixed during both pressure solves, so their iterations reuse
// these numbers instead of re-evaluating the kernel (the pair order is the neighbour lists' order).
#pragma once
#include <span>
#include <vector>

#include "core/types.h"
#include "sph/kernels.h"
#include "sph/neighborhood.h"

namespace gsph::sph {

// Fluid pairs keep only the gradient (read by every solver iteration); their W is needed once per
// step (densities), so it goes into per-particle sums in the same pass: 8 bytes less per pair, and
// the density pass does not take every distance again.
// The fluid gradient is stored in single precision: 12 instead of 24 bytes per pair, the largest
// table of a step. It is computed in double and rounded once (relative error <= 6e-8, far below
// the solvers' 1e-4 tolerances); every sum that reads it stays in double. Rounding keeps
// grad W_ji = -grad W_ij bitwise, so the pairwise forces still conserve momentum to round-off.
using PairGradient = Eigen::Vector3f;

// The stored gradient read back in double through a volatile view. A plain g.cast<double>() next
// to the rounding is miscompiled by GCC 12 at -O2: its vectoriser folds the round trip
// double -> float -> double into the unrounded value (observed in compute_pair_kernels, where
// the per-particle sums must be the sums over the stored table).
inline Vec3 stored_gradient(const PairGradient& g) {
  const volatile float* c = g.data();
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

// Per fluid particle, the sums over its fluid pairs that the density and the DFSPH factor take
// (BK17 Eq. 11), in list order; the boundary terms are added to them afterwards.
struct FluidPairSums {
  double density_kg_m3 = 0;              // m_i W(0) + sum_j m_j W_ij
  Vec3 mass_grad_sum = Vec3::Zero();      // sum_j m_j grad_i W_ij
  double mass_grad_squares = 0;           // sum_j |m_j grad_i W_ij|^2
};

struct PairKernels {
  // [fluid pairs] grad_i W(x_i - x_j), aligned with neighbors.fluid
  std::vector<PairGradient> fluid_grad_w;
  std::vector<FluidPairSums> fluid_sums;  // [fluid particles]
  std::vector<double> boundary_w;     // [boundary pairs] W(|x_i - x_b|), aligned with neighbors.boundary
  std::vector<Vec3> boundary_grad_w;  // [boundary pairs] grad_i W(x_i - x_b)
};

void compute_pair_kernels(PairKernels& pairs, const Kernel& kernel,
                          std::span<const Vec3> fluid_positions_m,
                          std::span<const double> fluid_mass_kg,
                          std::span<const Vec3> boundary_positions_m, const Neighborhood& neighbors);

// What every SPH sum of one step reads: the lists, their kernel terms and the boundary masses.
struct StepPairs {
  const Neighborhood& neighbors;
  const PairKernels& kernels;
  std::span<const double> boundary_mass_kg;  // rho0 * Psi_b per boundary particle (empty: none)
  // Multiples of q_i = p_i / rho_i^2 in the boundary pressure term: 1 for p_b = p_i applied once
  // (BoundaryPressure::own), 2 for the mirrored pressure p_i + p_b (mirrored_hydrostatic, whose
  // p_b - p_i part is the known acceleration of sph/boundary_hydrostatic.h).
  double boundary_pressure_factor = 1.0;
};

}  // namespace gsph::sph
