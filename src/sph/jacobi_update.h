// How a DFSPH solve turns each particle's error into a stiffness increment (both solves share it).
#pragma once

namespace gsph::sph {

enum class JacobiUpdate {
  // BK17 Algorithms 2 and 3 as the reference implementation runs them: only compression raises a
  // particle's stiffness (increment = omega * max(e_i, 0) * factor_i), nothing lowers it within a
  // step; the warm start is a fraction of last step's sum, on compressed particles only.
  compression_only,
  // Projected Jacobi on the accumulated stiffness: total_i <- max(total_i + omega * e_i * factor_i, 0),
  // so expansion lowers a positive stiffness (a complementarity solve, see density_solve.cpp).
  projected,
};

}  // namespace gsph::sph
