#include "reference/direct_solve.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>

#include "core/errors.h"
#include "reference/factorization_workspace.h"

namespace gsph::reference {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// P, [n][|S|]: column c selects the c-th active particle, so G P = G_S and P^T A P = A_SS.
SparseMatrix selection(const std::vector<char>& active, std::vector<Index>& members) {
  members.clear();
  for (std::size_t i = 0; i < active.size(); ++i)
    if (active[i]) members.push_back(static_cast<Index>(i));
  SparseMatrix P(static_cast<Eigen::Index>(active.size()), static_cast<Eigen::Index>(members.size()));
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t c = 0; c < members.size(); ++c) entries.emplace_back(members[c], c, 1.0);
  P.setFromTriplets(entries.begin(), entries.end());
  return P;
}
}  // namespace

DensitySystem assemble_system(const ParticleSet& particles, const sph::StepPairs& pairs) {
  const Clock::time_point start = Clock::now();
  DensitySystem s;
  s.G = assemble_pressure_acceleration(particles, pairs);
  s.symmetric = is_symmetric_system(particles, pairs);
  // Then D = -G^T exactly (density_system.h), which saves assembling D.
  if (s.symmetric)
    s.A = -SparseMatrix(s.G.transpose() * s.G);
  else
    s.A = assemble_density_rate(particles, pairs) * s.G;
  s.diagonal = s.A.diagonal();
  s.assembly_s = seconds_since(start);
  return s;
}

DirectFactorization default_factorization(const DensitySystem& system) {
  return system.symmetric ? DirectFactorization::cholmod_llt : DirectFactorization::umfpack_lu;
}

DirectSolveResult solve_on_active_set(const DensitySystem& system, const Vector& b,
                                      const std::vector<char>& active,
                                      DirectFactorization factorization) {
  GSPH_CHECK(active.size() == static_cast<std::size_t>(system.A.rows()), "one flag per particle");
  GSPH_CHECK(factorization != DirectFactorization::cholmod_llt || system.symmetric,
             "CHOLMOD factors G^T G, which is -A only for a symmetric system (is_symmetric_system)");
  keep_factorization_workspace_in_heap();
  DirectSolveResult result;
  result.factorization = factorization;
  result.q = Vector::Zero(system.A.rows());
  Clock::time_point start = Clock::now();
  std::vector<Index> members;
  const SparseMatrix P = selection(active, members);
  const SparseMatrix A_active = P.transpose() * system.A * P;
  Vector b_active(members.size());
  for (std::size_t c = 0; c < members.size(); ++c) b_active[c] = b[members[c]];
  if (members.empty()) {
    result.factorization_ok = true;
    return result;
  }
  Vector q_active;
  if (factorization == DirectFactorization::cholmod_llt) {
    const SparseMatrix G_active = system.G * P;
    const SparseMatrix normal = G_active.transpose() * G_active;  // = -A_SS, SPD on a valid set
    result.timings.assembly_s = seconds_since(start);
    start = Clock::now();
    Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
    llt.compute(normal);
    result.timings.factorization_s = seconds_since(start);
    if (llt.info() != Eigen::Success) return result;
    start = Clock::now();
    q_active = llt.solve(-b_active);
    result.timings.solve_s = seconds_since(start);
  } else {
    result.timings.assembly_s = seconds_since(start);
    start = Clock::now();
    Eigen::UmfPackLU<SparseMatrix> lu;
    lu.compute(A_active);
    result.timings.factorization_s = seconds_since(start);
    if (lu.info() != Eigen::Success) return result;
    start = Clock::now();
    q_active = lu.solve(b_active);
    result.timings.solve_s = seconds_since(start);
  }
  result.factorization_ok = q_active.allFinite();
  if (!result.factorization_ok) return result;
  const double b_norm = b_active.norm();
  result.relative_residual = (A_active * q_active - b_active).norm() / (b_norm > 0 ? b_norm : 1.0);
  for (std::size_t c = 0; c < members.size(); ++c) result.q[members[c]] = q_active[c];
  return result;
}

}  // namespace gsph::reference
