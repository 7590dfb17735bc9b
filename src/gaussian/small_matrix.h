// 3x3 operations of the per-Gaussian update, inline. They run once per Gaussian per step; at -O2
// Eigen's generic inverse and norms stayed function calls and cost more than the pair sums.
#pragma once
#include <cmath>

#include "core/types.h"

namespace gsph::gaussian {

// Cofactor (i, j) of m, with the rows and columns taken cyclically.
template <int i, int j>
inline double cofactor(const Mat3& m) {
  constexpr int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  return m(i1, j1) * m(i2, j2) - m(i1, j2) * m(i2, j1);
}

// m^-1 as the transposed cofactors over the determinant, expanded along column 0 (Eigen's order
// of operations, so the rounding is that of Mat3::inverse()); NaN or inf when m is singular.
inline Mat3 inverse_by_cofactors(const Mat3& m) {
  const double c00 = cofactor<0, 0>(m), c10 = cofactor<1, 0>(m), c20 = cofactor<2, 0>(m);
  const double inv_det = 1.0 / (c00 * m(0, 0) + c10 * m(1, 0) + c20 * m(2, 0));
  Mat3 inverse;
  inverse(0, 0) = c00 * inv_det;
  inverse(0, 1) = c10 * inv_det;
  inverse(0, 2) = c20 * inv_det;
  inverse(1, 0) = cofactor<0, 1>(m) * inv_det;
  inverse(1, 1) = cofactor<1, 1>(m) * inv_det;
  inverse(1, 2) = cofactor<2, 1>(m) * inv_det;
  inverse(2, 0) = cofactor<0, 2>(m) * inv_det;
  inverse(2, 1) = cofactor<1, 2>(m) * inv_det;
  inverse(2, 2) = cofactor<2, 2>(m) * inv_det;
  return inverse;
}

// The matrix 1-norm, the largest column sum of absolute values. Not finite for the inverse of a
// singular or NaN matrix: its entries are then all inf or NaN.
inline double one_norm(const Mat3& m) {
  double column[3];
  for (int c = 0; c < 3; ++c) column[c] = std::fabs(m(0, c)) + std::fabs(m(1, c)) + std::fabs(m(2, c));
  const double larger = column[0] > column[1] ? column[0] : column[1];
  return larger > column[2] ? larger : column[2];
}

// A S A^T for symmetric S: A S in full, then the upper triangle of (A S) A^T mirrored, so the
// stored matrix is symmetric exactly. Scalar sums: Eigen's product stayed a call at -O2.
inline Mat3 symmetric_congruence(const Mat3& a, const Mat3& s) {
  double as[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) as[i][j] = a(i, 0) * s(0, j) + a(i, 1) * s(1, j) + a(i, 2) * s(2, j);
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      out(i, j) = out(j, i) = as[i][0] * a(j, 0) + as[i][1] * a(j, 1) + as[i][2] * a(j, 2);
  return out;
}

}  // namespace gsph::gaussian
