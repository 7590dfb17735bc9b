// Direct sparse solve of the DFSPH density system A q = b (density_system.h) on an active set:
// CHOLMOD's supernodal Cholesky on G_S^T G_S for uniform masses with the wall pressure term carried
// once (A_SS = -G_S^T G_S is symmetric), UMFPACK's LU on A_SS otherwise. Unknowns outside the set are fixed at q = 0, as the clamped
// particles of DFSPH's projected iteration are.
#pragma once
#include <vector>

#include "reference/density_system.h"

namespace gsph::reference {

enum class DirectFactorization { cholmod_llt, umfpack_lu };

struct DirectSolveTimings {
  double assembly_s = 0;       // G (and D, A) from the pair kernels, and the active-set matrix
  double factorization_s = 0;  // symbolic + numeric
  double solve_s = 0;          // triangular solves
};

struct DirectSolveResult {
  Vector q;                         // [n] p / rho^2; exactly 0 outside the active set
  double relative_residual = 0;     // |A_SS q_S - b_S| / |b_S| with the assembled A
  DirectFactorization factorization = DirectFactorization::cholmod_llt;
  DirectSolveTimings timings;
  bool factorization_ok = false;    // false: singular/indefinite set (q left at 0)
};

// The assembled operators of one step, reused across active-set iterations.
struct DensitySystem {
  SparseMatrix G;   // [3n][n]
  SparseMatrix A;   // [n][n] = D G
  Vector diagonal;  // A_ii
  bool symmetric = true;  // A = -G^T G (is_symmetric_system)
  double assembly_s = 0;
};

DensitySystem assemble_system(const ParticleSet& particles, const sph::StepPairs& pairs);

// Solves A_SS q_S = b_S for S = {i : active[i]}; `active` has n entries. `factorization` chooses
// the method; CHOLMOD requires a symmetric system (it factors -A_SS = G_S^T G_S).
DirectSolveResult solve_on_active_set(const DensitySystem& system, const Vector& b,
                                      const std::vector<char>& active,
                                      DirectFactorization factorization);

// CHOLMOD for a symmetric system, UMFPACK otherwise.
DirectFactorization default_factorization(const DensitySystem& system);

}  // namespace gsph::reference
