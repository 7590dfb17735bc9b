// The covariance_models validation case (docs/validation.md#covariance_models): the models of
// gaussian/covariance_models.h against closed forms. Relaxation toward s^2 I: the exact decay at
// rest, the discrete and the continuous (Oldroyd-B) steady state under simple shear and its first
// order in dt. Yu & Turk's kernels: isotropic inside a lattice, flat and normal-aligned on a face
// with the axis ratio of the enumerated neighbour moments, the clamp in a one-layer sheet, the
// volume, isotropic below N_eps, turned with the cloud. Their blend: the exact decay at rest.
#pragma once
#include <vector>

#include "sph/neighborhood.h"
#include "validation/case_result.h"

namespace gsph::validation {

// Every pair within `radius_m` (self excluded) by direct comparison, in index order.
sph::NeighborList neighbours_by_direct_search(const std::vector<Vec3>& positions_m, double radius_m);

CaseResult run_covariance_models(const CaseOptions& options);

}  // namespace gsph::validation
