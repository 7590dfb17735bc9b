// The density constraint with non-negative pressure as a linear complementarity problem, solved
// by an active-set loop on an assembled system (direct_solve.h): predicted errors
// e = e0 + dt^2 A q with q >= 0, e <= 0 and q_i e_i = 0 (pressure only where the particle is
// exactly at rho0; uncompressed particles carry none). Solve on S; drop particles with q < 0; add
// particles outside S that are still compressed; repeat until S is stable.
#pragma once
#include <vector>

#include "reference/direct_solve.h"

namespace gsph::reference {

struct ComplementaritySettings {
  int max_iterations = 50;  // factorisations
  // A particle outside S re-enters it when its error exceeds this (kg/m^3): above the round-off
  // of the predicted density, so the set does not flicker.
  double activation_error_kg_m3 = 0;
};

struct ComplementaritySolution {
  Vector q;      // [n], >= 0
  Vector error;  // e0 + dt^2 A q, kg/m^3
  int iterations = 0;
  std::vector<double> history_percent;  // average compression after each solve, % of rho0
  bool stable = false;  // the active set stopped changing
  std::size_t active_particles = 0;
  double relative_residual = 0;  // of the last linear solve
  DirectSolveTimings timings;    // summed
  // max_i of |e_i| where q_i > 0, max(e_i, 0) where q_i = 0: zero for an exact solution, kg/m^3.
  double complementarity_residual_kg_m3 = 0;
};

// `start`: the first active set (n entries); particles with A_ii = 0 (no neighbours: no pressure
// acts on them), and those `eligible` (when given) excludes, never enter.
ComplementaritySolution solve_complementarity(const DensitySystem& system, const Vector& initial_error,
                                              double dt_s, double rest_density_kg_m3,
                                              std::vector<char> start,
                                              const ComplementaritySettings& settings,
                                              const std::vector<char>* eligible = nullptr);

// Average over particles of max(e_i, 0) / rho0, in %: the error measure of solve_density.
double average_compression_percent(const Vector& error, double rest_density_kg_m3);

// The residual defined above, for any q >= 0 and its errors.
double complementarity_residual(const Vector& q, const Vector& error);

}  // namespace gsph::reference
