// The kernel_moments validation case: continuum moments of the kernels by quadrature and the
// discrete moments on a simple cubic lattice, computed through the neighbour search as the solver does.
#pragma once
#include "sph/kernels.h"
#include "validation/case_result.h"

namespace gsph::validation {

struct ContinuumMoments {
  double zeroth_minus_one = 0;     // integral of W dV - 1
  double first_gradient_max = 0;   // max component of |integral of grad W dV| (times h, unitless)
  double min_value = 0;            // min W over the quadrature grid (>= 0 expected)
  double max_value_outside = 0;    // max |W| and |grad W| (times h^4) at r >= h
  double gradient_fd_max_rel = 0;  // max relative difference of grad W to a central difference
};

// Midpoint quadrature on points_per_axis^3 points of the cube [-h, h]^3.
ContinuumMoments continuum_moments(const sph::Kernel& kernel, int points_per_axis);

struct LatticeMoments {
  int neighbours_including_self = 0;
  double zeroth_minus_one = 0;  // sum V W - 1
  double first_max = 0;         // max |sum V (x_j - x_i) W| / dx
  double gradient_diagonal = 0; // mean diagonal of G = sum V (x_j - x_i) (x) grad W
  double gradient_diagonal_spread = 0;  // max - min of the three diagonal entries
  double gradient_off_diagonal_max = 0;
};

// At the centre particle of a cubic lattice of spacing dx (volume dx^3) with support radius
// support_in_spacings * dx; jitter (fraction of dx, uniform, fixed seed) displaces the neighbours.
LatticeMoments lattice_moments(sph::KernelType type, double support_in_spacings, double jitter,
                               unsigned seed);

CaseResult run_kernel_moments(const CaseOptions& options);

}  // namespace gsph::validation
