#include "sim/covariance_hook.h"

#include <cstdio>

namespace gsph::sim {

PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings) {
  return [settings](const PostStepContext& context) {
    const gaussian::CovarianceUpdateReport report = gaussian::advance_covariances(
        context.fluid, context.neighbors.fluid, context.kernels.fluid_grad_w,
        context.kernel.support_radius_m(), context.dt_s, settings);
    context.stats.stretch_limited = static_cast<long>(report.stretch_limited);
    if (report.singular > 0)
      std::fprintf(stderr,
                   "warning: step %ld: covariance step matrix singular for %zu particles (first: "
                   "particle %u); their Sigma was kept\n",
                   context.step, report.singular, *report.first_singular_particle);
  };
}

}  // namespace gsph::sim
