#include "reference/independent_system.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace gsph::reference {

namespace {

using Triplet = Eigen::Triplet<double>;

double sigma(double h) { return 8.0 / (std::numbers::pi * h * h * h); }

// Cells of edge h keyed by their integer coordinates; every pair within h is in adjacent cells.
class CellHash {
 public:
  CellHash(std::span<const Vec3> points, double h) : points_(points), h_(h) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cell_of(points[i]))].push_back(i);
  }
  // Calls f(j, x_i - x_j, |x_i - x_j|) for every point j within h of x (j in order of cells).
  template <class F>
  void for_each_within(const Vec3& x, F&& f) const {
    const Eigen::Vector3i c = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (std::size_t j : it->second) {
            const Vec3 r = x - points_[j];
            const double d = r.norm();
            if (d < h_) f(j, r, d);
          }
        }
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& x) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(x[0] / h_)), static_cast<int>(std::floor(x[1] / h_)),
                           static_cast<int>(std::floor(x[2] / h_)));
  }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c[0]) * 1000003LL + c[1]) * 1000033LL + c[2];
  }
  std::span<const Vec3> points_;
  double h_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

double cubic_spline_value(double r_m, double h_m) {
  const double q = r_m / h_m;
  if (q >= 1) return 0;
  if (q <= 0.5) return sigma(h_m) * (6 * q * q * q - 6 * q * q + 1);
  return sigma(h_m) * 2 * (1 - q) * (1 - q) * (1 - q);
}

double cubic_spline_gradient_over_r(double r_m, double h_m) {
  const double q = r_m / h_m;
  if (q >= 1 || r_m <= 0) return 0;
  // dW/dq = sigma (18 q^2 - 12 q) for q <= 1/2, -6 sigma (1 - q)^2 beyond; dW/dr = dW/dq / h.
  const double dw_dq = q <= 0.5 ? sigma(h_m) * (18 * q * q - 12 * q) : -6 * sigma(h_m) * (1 - q) * (1 - q);
  return dw_dq / (h_m * r_m);
}

IndependentSystem build_independent_system(const IndependentInput& in) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = in.position_m.size();
  const double h = in.support_radius_m;
  const double rho0 = in.rest_density_kg_m3;
  IndependentSystem out;
  const CellHash fluid(in.position_m, h);
  const CellHash walls(in.boundary_position_m, h);

  // Akinci 2012 Eq. 4: Psi_b = 1 / sum_k W_bk over the boundary particles (b itself included).
  out.boundary_volume_m3.resize(in.boundary_position_m.size());
  for (std::size_t b = 0; b < in.boundary_position_m.size(); ++b) {
    double sum = 0;
    walls.for_each_within(in.boundary_position_m[b],
                          [&](std::size_t, const Vec3&, double d) { sum += cubic_spline_value(d, h); });
    out.boundary_volume_m3[b] = 1.0 / sum;
  }

  out.density_kg_m3 = Vector::Zero(static_cast<Eigen::Index>(n));
  out.density_rate_kg_m3_s = Vector::Zero(static_cast<Eigen::Index>(n));
  out.density_rate_magnitude = Vector::Zero(static_cast<Eigen::Index>(n));
  out.neighbour_count.assign(n, 0);
  std::vector<Triplet> g_entries, d_entries;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = in.position_m[i];
    const Vec3& v = in.velocity_m_s[i];
    double rho = 0, rate = 0, magnitude = 0;
    Vec3 own = Vec3::Zero();   // sum_j m_j gradW_ij
    Vec3 wall = Vec3::Zero();  // sum_b m_b gradW_ib
    fluid.for_each_within(x, [&](std::size_t j, const Vec3& r, double d) {
      const double m = in.mass_kg[j];
      rho += m * cubic_spline_value(d, h);
      if (j == i) return;
      ++out.fluid_pairs;
      ++out.neighbour_count[i];
      const Vec3 grad = cubic_spline_gradient_over_r(d, h) * r;  // grad_i W_ij
      rate += m * (v - in.velocity_m_s[j]).dot(grad);
      magnitude += std::abs(m * (v - in.velocity_m_s[j]).dot(grad));
      own += m * grad;
      for (int c = 0; c < 3; ++c) {
        g_entries.emplace_back(3 * i + c, j, -m * grad[c]);   // G_ij = -m_j gradW_ij
        d_entries.emplace_back(i, 3 * j + c, -m * grad[c]);   // D_ij = -m_j gradW_ij^T
      }
    });
    walls.for_each_within(x, [&](std::size_t b, const Vec3& r, double d) {
      const double m = rho0 * out.boundary_volume_m3[b];
      ++out.neighbour_count[i];
      rho += m * cubic_spline_value(d, h);
      const Vec3 grad = cubic_spline_gradient_over_r(d, h) * r;
      rate += m * v.dot(grad);
      magnitude += std::abs(m * v.dot(grad));
      wall += m * grad;
    });
    const Vec3 pushed = own + in.boundary_pressure_factor * wall;
    for (int c = 0; c < 3; ++c) {
      g_entries.emplace_back(3 * i + c, i, -pushed[c]);        // G_ii
      d_entries.emplace_back(i, 3 * i + c, own[c] + wall[c]);  // D_ii
    }
    out.density_kg_m3[i] = rho;
    out.density_rate_kg_m3_s[i] = rate;
    out.density_rate_magnitude[i] = magnitude;
  }
  SparseMatrix G(3 * n, n), D(n, 3 * n);
  G.setFromTriplets(g_entries.begin(), g_entries.end());
  D.setFromTriplets(d_entries.begin(), d_entries.end());
  out.system.G = G;
  out.system.A = SparseMatrix(D * G);
  out.system.diagonal = out.system.A.diagonal();
  // With the wall term carried once, A = -G^T G exactly when the masses are uniform (CHOLMOD).
  out.system.symmetric = in.boundary_pressure_factor == 1 &&
                         std::all_of(in.mass_kg.begin(), in.mass_kg.end(),
                                     [&](double m) { return m == in.mass_kg.front(); });
  out.system.assembly_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gsph::reference
