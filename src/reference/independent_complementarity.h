// The complementarity problem of complementarity.h (q >= 0, e = e0 + dt^2 A q <= 0, q_i e_i = 0)
// solved by the independent reference's own active-set loop and its own linear algebra (Eigen's
// SparseLU, not SuiteSparse), so that it shares nothing with the solver's direct solve but the
// problem statement.
#pragma once
#include <vector>

#include "reference/density_system.h"

namespace gsph::reference {

struct IndependentComplementarity {
  Vector q;          // [n], >= 0
  Vector error;      // e0 + dt^2 A q, kg/m^3
  int solves = 0;    // factorisations
  bool stable = false;  // the active set stopped changing
  bool factorized = true;  // every A_SS was factorised
  std::size_t active_particles = 0;
  // max |e_i| where q_i > 0, dt^2 |A_ii q_i| where q_i < 0, max(e_i, 0) where q_i = 0, over the
  // constrained particles, kg/m^3: zero for an exact solution.
  double complementarity_residual_kg_m3 = 0;
};

// Starts from the compressed particles; drops those whose q falls below 0, adds those outside the
// set whose error exceeds `activation_kg_m3`, until the set is stable or `max_solves`. Particles
// with A_ii = 0 and those `constrained` (when given) excludes carry no pressure and no constraint.
IndependentComplementarity solve_independent_complementarity(const SparseMatrix& A, const Vector& e0,
                                                             double dt_s, double activation_kg_m3,
                                                             const std::vector<char>* constrained = nullptr,
                                                             int max_solves = 50);

}  // namespace gsph::reference
