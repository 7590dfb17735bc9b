#include "validation/shear_mode_lattice_rate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/errors.h"

namespace gsph::validation {

namespace {

// W(q) h^3 and dW/dq h^3 at q = r / h: the cubic spline (Monaghan 1992, support-radius form,
// sigma = 8 / pi) and Wendland C2 (Wendland 1995, sigma = 21 / (2 pi)), written out again here.
struct KernelShape {
  double value;
  double slope;
};

KernelShape kernel_shape(sph::KernelType kernel, double q) {
  if (q >= 1) return {0, 0};
  if (kernel == sph::KernelType::cubic_spline) {
    const double sigma = 8 / std::numbers::pi;
    if (q <= 0.5) return {sigma * (1 - 6 * q * q + 6 * q * q * q), sigma * (-12 * q + 18 * q * q)};
    return {sigma * 2 * std::pow(1 - q, 3), sigma * -6 * std::pow(1 - q, 2)};
  }
  const double sigma = 21 / (2 * std::numbers::pi);
  return {sigma * std::pow(1 - q, 4) * (1 + 4 * q), sigma * -20 * q * std::pow(1 - q, 3)};
}

// One lattice offset inside the support: (a, b, c) spacings, W h^3 and the pair weight
// 2(d+2) nu x^2 |W'| h^3 / (|x| (|x|^2 + eps h^2)) (zero for the offset 0).
struct Offset {
  int a, b, c;
  double value;
  double viscous_weight;
};

std::vector<Offset> support_offsets(const ShearModeLattice& s) {
  GSPH_CHECK(s.support_radius_m > 0 && s.particle_radius_m > 0, "positive radii");
  const double h = s.support_radius_m, spacing = 2 * s.particle_radius_m;
  const int reach = static_cast<int>(std::ceil(h / spacing));
  std::vector<Offset> offsets;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double x = a * spacing, y = b * spacing, z = c * spacing;
        const double distance = std::sqrt(x * x + y * y + z * z);
        const KernelShape w = kernel_shape(s.kernel, distance / h);
        if (distance >= h) continue;
        const double regularised = distance * distance + s.regularisation_over_h2 * h * h;
        const double weight = distance == 0 ? 0.0
                                            : 2 * (3 + 2) * s.kinematic_viscosity_m2_s * x * x *
                                                  std::abs(w.slope) / (h * distance * regularised);
        offsets.push_back({a, b, c, w.value, weight});
      }
  return offsets;
}

}  // namespace

double shear_mode_lattice_rate_1_s(const ShearModeLattice& s) {
  const double spacing = 2 * s.particle_radius_m;
  double density_sum = 0, rate_sum = 0;  // S h^3 and lambda S h^3
  for (const Offset& o : support_offsets(s)) {
    density_sum += o.value;
    rate_sum += (1 - std::cos(s.wavenumber_1_m * o.c * spacing)) * o.viscous_weight;
  }
  return rate_sum / density_sum;
}

double shear_mode_face_shift_bound(const ShearModeLattice& s, const std::array<int, 3>& counts) {
  const std::vector<Offset> offsets = support_offsets(s);
  const double spacing = 2 * s.particle_radius_m;
  const double lambda = shear_mode_lattice_rate_1_s(s);
  const auto [nx, ny, nz] = counts;
  auto inside = [&](int a, int b, int c) {
    return a >= 0 && a < nx && b >= 0 && b < ny && c >= 0 && c < nz;
  };
  auto mode = [&](int c) { return std::cos(s.wavenumber_1_m * (c + 0.5) * spacing); };
  // S_i = rho_i h^3 / m over the block (m_j / rho_ij = 2 / (S_i + S_j)).
  auto density_sum = [&](int a, int b, int c) {
    double sum = 0;
    for (const Offset& o : offsets)
      if (inside(a + o.a, b + o.b, c + o.c)) sum += o.value;
    return sum;
  };
  int reach = 0;  // the farthest neighbour, in spacings
  for (const Offset& o : offsets) reach = std::max(reach, std::abs(o.c));
  double shift = 0, norm = 0;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        const double c_i = mode(c);
        norm += c_i * c_i;
        // Itself and its neighbours with full neighbourhoods: (L c)_i = lambda c_i exactly.
        const int full = 2 * reach;
        if (a >= full && a < nx - full && b >= full && b < ny - full && c >= full && c < nz - full)
          continue;
        const double s_i = density_sum(a, b, c);
        double operator_c = 0;  // (L c)_i, the x component of -a_i / U
        for (const Offset& o : offsets) {
          if (o.viscous_weight == 0 || !inside(a + o.a, b + o.b, c + o.c)) continue;
          const double s_j = density_sum(a + o.a, b + o.b, c + o.c);
          operator_c += 2 / (s_i + s_j) * (c_i - mode(c + o.c)) * o.viscous_weight;
        }
        shift += std::abs(c_i) * std::abs(operator_c - lambda * c_i);
      }
  return shift / (lambda * norm);
}

double explicit_euler_decay_rate_1_s(double rate_1_s, double dt_s) {
  GSPH_CHECK(rate_1_s * dt_s < 1, "explicit Euler keeps the sign of the mode");
  return -std::log1p(-rate_1_s * dt_s) / dt_s;
}

}  // namespace gsph::validation
