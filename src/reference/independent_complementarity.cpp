#include "reference/independent_complementarity.h"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

namespace gsph::reference {

namespace {

using Triplet = Eigen::Triplet<double>;

// A_SS for the particles `members` (ascending), as a compressed sparse matrix.
SparseMatrix restricted(const SparseMatrix& A, const std::vector<Eigen::Index>& members,
                        const std::vector<Eigen::Index>& position) {
  std::vector<Triplet> entries;
  for (std::size_t col = 0; col < members.size(); ++col)
    for (SparseMatrix::InnerIterator it(A, members[col]); it; ++it)
      if (position[it.row()] >= 0) entries.emplace_back(position[it.row()], col, it.value());
  const auto m = static_cast<Eigen::Index>(members.size());
  SparseMatrix sub(m, m);
  sub.setFromTriplets(entries.begin(), entries.end());
  return sub;
}

}  // namespace

IndependentComplementarity solve_independent_complementarity(const SparseMatrix& A, const Vector& e0,
                                                             double dt_s, double activation_kg_m3,
                                                             const std::vector<char>* constrained,
                                                             int max_solves) {
  const Eigen::Index n = e0.size();
  std::vector<char> may_act(n);
  for (Eigen::Index i = 0; i < n; ++i)
    may_act[i] = A.coeff(i, i) != 0 && (constrained == nullptr || (*constrained)[i]);
  std::vector<char> active(n);
  for (Eigen::Index i = 0; i < n; ++i) active[i] = may_act[i] && e0[i] > 0;
  IndependentComplementarity out;
  out.q = Vector::Zero(n);
  out.error = e0;
  const double dt2 = dt_s * dt_s;
  while (out.solves < max_solves) {
    std::vector<Eigen::Index> members, position(n, -1);
    for (Eigen::Index i = 0; i < n; ++i)
      if (active[i]) {
        position[i] = static_cast<Eigen::Index>(members.size());
        members.push_back(i);
      }
    out.q.setZero();
    if (!members.empty()) {
      const SparseMatrix sub = restricted(A, members, position);
      Vector rhs(static_cast<Eigen::Index>(members.size()));
      for (std::size_t k = 0; k < members.size(); ++k) rhs[k] = -e0[members[k]] / dt2;
      Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
      lu.compute(sub);
      ++out.solves;
      if (lu.info() != Eigen::Success) {
        out.factorized = false;
        break;
      }
      const Vector q = lu.solve(rhs);
      for (std::size_t k = 0; k < members.size(); ++k) out.q[members[k]] = q[k];
    } else {
      ++out.solves;
    }
    out.error = e0 + dt2 * (A * out.q);
    std::vector<char> next(n);
    for (Eigen::Index i = 0; i < n; ++i)
      next[i] = active[i] ? out.q[i] > 0 : may_act[i] && out.error[i] > activation_kg_m3;
    if (next == active) {
      out.stable = true;
      break;
    }
    active = std::move(next);
  }
  out.active_particles = 0;
  out.complementarity_residual_kg_m3 = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!may_act[i]) continue;
    out.active_particles += out.q[i] > 0 ? 1 : 0;
    // A negative q (tension) counts as the density change it causes, dt^2 |A_ii q_i|.
    const double violation = out.q[i] > 0   ? std::abs(out.error[i])
                             : out.q[i] < 0 ? dt2 * std::abs(A.coeff(i, i) * out.q[i])
                                            : std::max(out.error[i], 0.0);
    out.complementarity_residual_kg_m3 = std::max(out.complementarity_residual_kg_m3, violation);
  }
  return out;
}

}  // namespace gsph::reference
