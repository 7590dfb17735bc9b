#include "validation/filling_shapes.h"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace gsph::validation {

namespace {

constexpr double kPi = std::numbers::pi;

// A fixed pseudo-random value in [0, 1) per Gaussian and stream (the splitmix64 finaliser):
// varied, uncorrelated with the point layout (a golden-ratio sequence would line up with the
// Fibonacci sphere's golden angle), and the same on every platform.
double sequence_value(std::size_t n, std::uint64_t stream) {
  std::uint64_t z = std::uint64_t(n) * 0x9E3779B97F4A7C15ULL + stream * 0xD1B54A32D192ED03ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

void add_gaussian(ParticleSet& set, const Vec3& position, const Vec3& normal, double spacing) {
  const std::size_t n = set.size();
  set.resize(n + 1);
  set.position_m[n] = position;
  const Vec3 u = normal.unitOrthogonal();
  const Vec3 v = normal.cross(u);
  const double tangent = 0.5 * spacing, across = 0.05 * spacing;
  set.covariance_m2[n] = tangent * tangent * (u * u.transpose() + v * v.transpose()) +
                         across * across * normal * normal.transpose();
  set.opacity[n] = 0.3 + 0.7 * sequence_value(n, 1);
  for (int c = 0; c < 3; ++c)
    set.sh_coefficients[3 * n + c] = float(sequence_value(n, 2 + c) - 0.5);
}

}  // namespace

TestShape sphere_shell(double radius_m, double spacing_m) {
  TestShape shape;
  shape.name = "sphere";
  // Fibonacci sphere: equal-area points at mean spacing `spacing_m`.
  const std::size_t count = std::size_t(std::lround(4 * kPi * radius_m * radius_m /
                                                    (spacing_m * spacing_m)));
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  for (std::size_t n = 0; n < count; ++n) {
    const double z = 1.0 - (2.0 * n + 1.0) / double(count);
    const double ring = std::sqrt(1.0 - z * z);
    const Vec3 normal(ring * std::cos(golden_angle * n), ring * std::sin(golden_angle * n), z);
    add_gaussian(shape.surface, radius_m * normal, normal, spacing_m);
  }
  shape.signed_distance_m = [radius_m](const Vec3& x) { return x.norm() - radius_m; };
  shape.inset_volume_m3 = [radius_m](double m) {
    return 4.0 / 3.0 * kPi * std::pow(radius_m - m, 3);
  };
  return shape;
}

TestShape torus_shell(double major_radius_m, double minor_radius_m, double spacing_m) {
  TestShape shape;
  shape.name = "torus";
  const int rings = int(std::lround(2 * kPi * minor_radius_m / spacing_m));
  for (int a = 0; a < rings; ++a) {
    const double v = 2 * kPi * (a + 0.5) / rings;
    const double rho = major_radius_m + minor_radius_m * std::cos(v);
    const int around = int(std::lround(2 * kPi * rho / spacing_m));
    for (int b = 0; b < around; ++b) {
      const double u = 2 * kPi * (b + 0.5 * (a % 2)) / around;
      const Vec3 normal(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      const Vec3 centre(major_radius_m * std::cos(u), major_radius_m * std::sin(u), 0);
      add_gaussian(shape.surface, centre + minor_radius_m * normal, normal, spacing_m);
    }
  }
  shape.signed_distance_m = [=](const Vec3& x) {
    const double rho = std::hypot(x.x(), x.y());
    return std::hypot(rho - major_radius_m, x.z()) - minor_radius_m;
  };
  shape.inset_volume_m3 = [=](double m) {  // Pappus: 2 pi R * pi (a - m)^2
    return 2 * kPi * kPi * major_radius_m * (minor_radius_m - m) * (minor_radius_m - m);
  };
  return shape;
}

TestShape box_shell(const Vec3& half_extent_m, double spacing_m) {
  TestShape shape;
  shape.name = "box";
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const int n1 = int(std::lround(2 * half_extent_m[a1] / spacing_m));
      const int n2 = int(std::lround(2 * half_extent_m[a2] / spacing_m));
      // Each face holds its edges' points only for the lower axis index, so edges are not doubled.
      for (int i = 0; i <= n1; ++i)
        for (int j = 0; j <= n2; ++j) {
          const bool on_edge1 = i == 0 || i == n1, on_edge2 = j == 0 || j == n2;
          if ((on_edge1 && a1 < axis) || (on_edge2 && a2 < axis)) continue;
          Vec3 x, normal = Vec3::Zero();
          x[axis] = side * half_extent_m[axis];
          x[a1] = -half_extent_m[a1] + 2 * half_extent_m[a1] * i / n1;
          x[a2] = -half_extent_m[a2] + 2 * half_extent_m[a2] * j / n2;
          normal[axis] = side;
          add_gaussian(shape.surface, x, normal, spacing_m);
        }
    }
  shape.signed_distance_m = [=](const Vec3& x) {
    const Vec3 q = x.cwiseAbs() - half_extent_m;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  };
  shape.inset_volume_m3 = [=](double m) {
    return 8 * (half_extent_m.x() - m) * (half_extent_m.y() - m) * (half_extent_m.z() - m);
  };
  return shape;
}

}  // namespace gsph::validation
