#include "sim/covariance_hook.h"

#include <cstdio>

namespace gsph::sim {

PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings) {
  return [settings](const PostStepContext& context) {
    const gaussian::CovarianceUpdateReport report = gaussian::update_covariances(
        context.fluid, context.neighbors, context.kernel, context.dt_s, settings);
    if (report.singular > 0)
      std::fprintf(stderr,
                   "warning: step %ld: covariance step matrix singular for %zu particles (first: "
                   "particle %u); their Sigma was kept\n",
                   context.step, report.singular, *report.first_singular_particle);
  };
}

}  // namespace gsph::sim
