// Initial SPH density of a particle set, as the solver sees it at the first step: rho_i =
// sum_j m_j W_ij including i itself, m = rho0 (2r)^3, with the project's kernels and neighbour
// search; and the statistics the filling ablation compares (mean, std, 5th percentile, share
// within 1 % of rho0).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"
#include "sph/kernels.h"

namespace gsph::validation {

// rho_i / rho0 for every position: (2r)^3 sum_j W(|x_i - x_j|) over j within h, self included.
std::vector<double> relative_densities(std::span<const Vec3> positions_m, const sph::Kernel& kernel,
                                       double particle_radius_m);

struct DensityStatistics {
  std::size_t count = 0;
  double mean = 0;
  double std_dev = 0;            // population standard deviation
  double percentile_5 = 0;       // value at rank floor(0.05 (n - 1)) of the sorted values
  double share_within_1_percent = 0;  // of |rho / rho0 - 1| <= 0.01
};

// Over the values with include[i] != 0 (all when `include` is empty); zeros when none.
DensityStatistics density_statistics(std::span<const double> relative_density,
                                     std::span<const std::uint8_t> include = {});

}  // namespace gsph::validation
