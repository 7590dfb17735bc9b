// The Gaussian covariance update as a post-step hook of the simulation (after each DFSPH step, one
// more pass over the neighbour lists; docs/design.md#step). Added by the Simulation when the case's
// "covariance" section has enabled = true.
#pragma once
#include "gaussian/covariance_update.h"
#include "sim/simulation.h"

namespace gsph::sim {

// Runs gaussian::update_covariances on the step's fluid, neighbour lists and kernel as the
// PostStepContext hands them over (its comment says to which positions the lists belong); the
// kernel gradients are evaluated at the current positions, so a pair that has left the support
// contributes zero.
// Then the stretch limit (gaussian/covariance_stretch_limit.h) bounds the updated Sigma against
// the one before the step. A singular step matrix is reported on stderr (step, count, first particle) and Sigma kept there.
PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings);

}  // namespace gsph::sim
