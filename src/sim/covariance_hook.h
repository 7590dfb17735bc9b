// The Gaussian covariance update as a post-step hook of the simulation (after each DFSPH step, one
// more pass over the neighbour lists; docs/design.md#step). Added by the Simulation when the case's
// "covariance" section has enabled = true.
#pragma once
#include "gaussian/covariance_update.h"
#include "sim/simulation.h"

namespace gsph::sim {

// Runs gaussian::advance_covariances on the step's fluid, neighbour lists and stored pair
// gradients as the PostStepContext hands them over (its comment says to which positions they
// belong), with the stretch limit against the Sigma before the step in the same pass. A singular
// step matrix is reported on stderr (step, count, first particle) and Sigma kept there. Then the
// covariance model's own step (gaussian/covariance_models.h; none for the paper's "flow").
PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings);

}  // namespace gsph::sim
