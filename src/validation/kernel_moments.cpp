#include "validation/kernel_moments.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sph/neighborhood.h"

namespace gsph::validation {

ContinuumMoments continuum_moments(const sph::Kernel& kernel, int points_per_axis) {
  const double h = kernel.support_radius_m();
  const double step = 2.0 * h / points_per_axis;
  const double cell_volume = step * step * step;
  ContinuumMoments m;
  double zeroth = 0;
  Vec3 first = Vec3::Zero();
  m.min_value = kernel.value(0.0);
  for (int a = 0; a < points_per_axis; ++a)
    for (int b = 0; b < points_per_axis; ++b)
      for (int c = 0; c < points_per_axis; ++c) {
        const Vec3 x(-h + (a + 0.5) * step, -h + (b + 0.5) * step, -h + (c + 0.5) * step);
        const double w = kernel.value(x.norm());
        zeroth += w * cell_volume;
        first += kernel.gradient(x) * cell_volume;
        m.min_value = std::min(m.min_value, w);
        if (x.norm() >= h)
          m.max_value_outside = std::max(
              {m.max_value_outside, std::abs(w), kernel.gradient(x).norm() * h * h * h * h});
      }
  m.zeroth_minus_one = zeroth - 1.0;
  m.first_gradient_max = first.cwiseAbs().maxCoeff() * h;
  // Central differences along random directions where |grad W| is not tiny.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double eps = 1e-6 * h;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x = Vec3(u(rng), u(rng), u(rng)) * h;
    const Vec3 g = kernel.gradient(x);
    if (g.norm() < 1e-3 * kernel.value(0.0) / h) continue;
    if (x.norm() > 0.98 * h || std::abs(x.norm() - 0.5 * h) < 0.01 * h) continue;  // kinks
    Vec3 fd;
    for (int d = 0; d < 3; ++d) {
      Vec3 e = Vec3::Zero();
      e[d] = eps;
      fd[d] = (kernel.value((x + e).norm()) - kernel.value((x - e).norm())) / (2 * eps);
    }
    m.gradient_fd_max_rel = std::max(m.gradient_fd_max_rel, (fd - g).norm() / g.norm());
  }
  return m;
}

LatticeMoments lattice_moments(sph::KernelType type, double support_in_spacings, double jitter,
                               unsigned seed) {
  const double dx = 1.0 / 64;  // a power of two: lattice coordinates are exact in binary
  const double h = support_in_spacings * dx;
  const sph::Kernel kernel(type, h);
  const int half = static_cast<int>(std::ceil(support_in_spacings)) + 1;
  std::vector<Vec3> points;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
  Index centre = 0;
  // Off the origin, exact in binary, so that the points at exactly h stay at h (excluded).
  const Vec3 origin(0.375 * dx, -1.25 * dx, 2.5 * dx);
  for (int a = -half; a <= half; ++a)
    for (int b = -half; b <= half; ++b)
      for (int c = -half; c <= half; ++c) {
        if (a == 0 && b == 0 && c == 0) centre = static_cast<Index>(points.size());
        Vec3 x = origin + Vec3(a, b, c) * dx;
        if (!(a == 0 && b == 0 && c == 0)) x += Vec3(u(rng), u(rng), u(rng));
        points.push_back(x);
      }
  sph::UniformGrid grid;
  grid.build(points, h);
  const std::vector<Vec3> query{points[centre]};
  const sph::NeighborList list = sph::find_neighbors(grid, points, query, h, false);
  const double volume = dx * dx * dx;
  double zeroth = 0;
  Vec3 first = Vec3::Zero();
  Mat3 g = Mat3::Zero();
  const Vec3& xi = points[centre];
  sph::for_each_neighbor(0, list, [&](Index j) {
    const Vec3 xij = xi - points[j];
    const double w = kernel.value(xij.norm());
    zeroth += volume * w;
    first += volume * (points[j] - xi) * w;
    g += volume * (points[j] - xi) * kernel.gradient(xij).transpose();
  });
  LatticeMoments m;
  m.neighbours_including_self = static_cast<int>(list.count(0));
  m.zeroth_minus_one = zeroth - 1.0;
  m.first_max = first.cwiseAbs().maxCoeff() / dx;
  m.gradient_diagonal = g.diagonal().mean();
  m.gradient_diagonal_spread = g.diagonal().maxCoeff() - g.diagonal().minCoeff();
  Mat3 off = g;
  off.diagonal().setZero();
  m.gradient_off_diagonal_max = off.cwiseAbs().maxCoeff();
  return m;
}

namespace {

// The unjittered h = 2 dx lattice values, from lattice_moments itself.
double row_exact_sum(sph::KernelType type) { return lattice_moments(type, 2, 0, 1).zeroth_minus_one; }
double row_exact_g(sph::KernelType type) { return lattice_moments(type, 2, 0, 1).gradient_diagonal; }

struct JitterBounds {
  double sum = 0;       // bound on |change of sum V W|
  double gradient = 0;  // bound on |change of any entry of G|
};

// Mean-value bounds for displacing each neighbour by at most delta = jitter * sqrt(3) * dx: for a
// neighbour at lattice distance r0, W changes by at most delta * max|W'| over [r0 - delta, r0 + delta];
// r (x) grad W = r W'(r) (rhat (x) rhat) changes by at most delta * max(|r W'' + W'| + 2|W'|)
// (the second term from turning rhat). Maxima by sampling the interval at 1000 points.
JitterBounds jittered_lattice_bounds(sph::KernelType type, double support_in_spacings, double jitter) {
  const double dx = 1.0;
  const double h = support_in_spacings * dx;
  const sph::Kernel kernel(type, h);
  const double delta = jitter * std::sqrt(3.0) * dx;
  const double volume = dx * dx * dx;
  JitterBounds b;
  const int half = static_cast<int>(std::ceil(support_in_spacings)) + 1;
  for (int a = -half; a <= half; ++a)
    for (int c = -half; c <= half; ++c)
      for (int e = -half; e <= half; ++e) {
        const double r0 = std::sqrt(double(a * a + c * c + e * e)) * dx;
        if (r0 == 0 || r0 - delta >= h) continue;
        double max_w1 = 0, max_g = 0;
        for (int s = 0; s <= 1000; ++s) {
          const double r = std::max(1e-9, r0 - delta + 2 * delta * s / 1000.0);
          const double w1 = kernel.derivative(r / h);
          const double w2 = (kernel.derivative((r + 1e-7) / h) - kernel.derivative((r - 1e-7) / h)) / 2e-7;
          max_w1 = std::max(max_w1, std::abs(w1));
          max_g = std::max(max_g, std::abs(r * w2 + w1) + 2 * std::abs(w1));
        }
        b.sum += volume * max_w1 * delta;
        b.gradient += volume * max_g * delta;
      }
  return b;
}

}  // namespace

CaseResult run_kernel_moments(const CaseOptions& options) {
  CaseResult r;
  r.name = "kernel_moments";
  const char* quadrature = "reference implementation's kernel test: |error| < 1e-5 on 50^3 points";
  for (sph::KernelType type : {sph::KernelType::cubic_spline, sph::KernelType::wendland_c2}) {
    const std::string k = sph::kernel_name(type);
    const ContinuumMoments c = continuum_moments(sph::Kernel(type, 0.02), 50);
    r.at_most(k + ".integral_W_minus_1", std::abs(c.zeroth_minus_one), 1e-5, quadrature);
    r.at_most_round_off(k + ".integral_gradW_times_h", c.first_gradient_max, 1e-5,
              "odd integrand on a symmetric grid: zero to round-off, limit as for integral W");
    r.report(k + ".min_W", c.min_value, "non-negative by the kernel's formula; the integral row sees a wrong branch");
    r.at_most(k + ".max_W_beyond_h", c.max_value_outside, 0.0, "compact support: exactly zero");
    r.at_most(k + ".gradient_vs_central_difference", c.gradient_fd_max_rel, 1e-6,
              "central difference with step 1e-6 h: truncation O(1e-12), round-off O(1e-10)");
  }
  // Lattice values at h = 2 dx and 3 dx: properties of the simple cubic lattice, not defects.
  // The expected numbers are the exact lattice sums; 1e-6 absolute allows for round-off only.
  struct LatticeRow {
    sph::KernelType type;
    double support;
    double sum_minus_one;
    double g_diagonal;
  };
  const char* lattice_source =
      "exact simple-cubic lattice sum (docs/validation.md#kernel_moments); 1e-6 absolute for "
      "round-off";
  for (const LatticeRow& row : {LatticeRow{sph::KernelType::cubic_spline, 2, -2.7534e-5, 1.020042},
                                LatticeRow{sph::KernelType::wendland_c2, 2, 3.38430e-2, 0.982305},
                                LatticeRow{sph::KernelType::cubic_spline, 3, 1.7947e-3, 1.010123}}) {
    const std::string k = std::string(sph::kernel_name(row.type)) + ".lattice_h" +
                          std::to_string(static_cast<int>(row.support)) + "dx";
    const LatticeMoments m = lattice_moments(row.type, row.support, 0.0, 1);
    r.near(k + ".sum_VW_minus_1", m.zeroth_minus_one, row.sum_minus_one, 1e-6, lattice_source);
    r.near(k + ".G_diagonal", m.gradient_diagonal, row.g_diagonal, 1e-6, lattice_source);
    r.at_most_round_off(k + ".sum_V_xji_W", m.first_max, 1e-12, "lattice point symmetry: zero to round-off");
    r.at_most_round_off(k + ".G_off_diagonal", m.gradient_off_diagonal_max, 1e-12,
              "lattice point symmetry: zero to round-off");
    if (row.support == 2 && row.type == sph::KernelType::cubic_spline)
      r.near(k + ".neighbours_incl_self", m.neighbours_including_self, 27, 0,
             "simple cubic lattice: 1 + 6 + 12 + 8 points within h = 2 dx");
  }
  // Jittered lattice (+-0.1 dx per coordinate, 20 seeds): reported, and held to the mean-value
  // bounds of jittered_lattice_bounds(), which are rigorous but loose (worst-case alignment of
  // every displacement).
  for (sph::KernelType type : {sph::KernelType::cubic_spline, sph::KernelType::wendland_c2}) {
    const std::string k = std::string(sph::kernel_name(type)) + ".jittered_h2dx";
    double worst_sum = 0, worst_g = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const LatticeMoments m = lattice_moments(type, 2, 0.1, seed);
      worst_sum = std::max(worst_sum, std::abs(m.zeroth_minus_one - row_exact_sum(type)));
      worst_g = std::max({worst_g, std::abs(m.gradient_diagonal - row_exact_g(type)) +
                                       m.gradient_diagonal_spread,
                          m.gradient_off_diagonal_max});
    }
    const JitterBounds bound = jittered_lattice_bounds(type, 2, 0.1);
    r.at_most(k + ".max_change_of_sum_VW", worst_sum, bound.sum,
              "mean-value bound: sum_j V max|W'| |delta_j| over the jitter ball (kernel_moments.cpp)");
    r.at_most(k + ".max_change_of_G", worst_g, bound.gradient,
              "mean-value bound on d(r (x) grad W): V max(|W''r + W'| + 2|W'|) |delta| (kernel_moments.cpp)");
  }
  if (!options.report_dir.empty()) write_metrics_csv(r, options.report_dir + "/kernel_moments.csv");
  return r;
}

}  // namespace gsph::validation
