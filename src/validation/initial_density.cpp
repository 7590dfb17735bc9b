#include "validation/initial_density.h"

#include <algorithm>
#include <cmath>

#include "sph/neighborhood.h"

namespace gsph::validation {

std::vector<double> relative_densities(std::span<const Vec3> positions_m, const sph::Kernel& kernel,
                                       double particle_radius_m) {
  const double h = kernel.support_radius_m();
  sph::UniformGrid grid;
  grid.build(positions_m, h);
  const sph::NeighborList list = sph::find_neighbors(grid, positions_m, positions_m, h, true);
  const double volume = std::pow(2 * particle_radius_m, 3);  // m / rho0 = (2r)^3
  std::vector<double> rho(positions_m.size());
  const long n = long(positions_m.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    double sum = kernel.value_at_zero();  // self
    sph::for_each_neighbor(Index(i), list, [&](Index j) {
      sum += kernel.value((positions_m[i] - positions_m[j]).norm());
    });
    rho[i] = volume * sum;
  }
  return rho;
}

DensityStatistics density_statistics(std::span<const double> relative_density,
                                     std::span<const std::uint8_t> include) {
  std::vector<double> v;
  for (std::size_t i = 0; i < relative_density.size(); ++i)
    if (include.empty() || include[i]) v.push_back(relative_density[i]);
  DensityStatistics s;
  s.count = v.size();
  if (v.empty()) return s;
  double sum = 0, within = 0;
  for (double x : v) {
    sum += x;
    within += std::abs(x - 1.0) <= 0.01 ? 1 : 0;
  }
  s.mean = sum / double(v.size());
  double sq = 0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.std_dev = std::sqrt(sq / double(v.size()));
  s.share_within_1_percent = within / double(v.size());
  std::sort(v.begin(), v.end());
  s.percentile_5 = v[std::size_t(std::floor(0.05 * double(v.size() - 1)))];
  return s;
}

}  // namespace gsph::validation
