// How anisotropic the Gaussians are: the fractions whose axis ratio (largest over smallest
// principal standard deviation) reaches 3.9 (the stretch limit's default cap is 4) and 2, and the
// median largest principal standard deviation over the particle radius r. Reported per frame with
// the rendering fidelity (render/fidelity.h).
#pragma once
#include <vector>

#include "core/types.h"

namespace gsph::gaussian {

struct ShapeStatistics {
  double ratio_at_least_3_9_fraction = 0;
  double ratio_at_least_2_fraction = 0;
  double median_largest_axis_over_r = 0;  // the lower median for an even count
};

// Eigenvalues of each Sigma (clamped at 0; a degenerate one counts as ratio infinity).
ShapeStatistics shape_statistics(const std::vector<Mat3>& covariances_m2, double particle_radius_m);

}  // namespace gsph::gaussian
