#include "sim/covariance_hook.h"

#include <cstdio>

namespace gsph::sim {

PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings) {
  return [settings, before = std::vector<Mat3>()](const PostStepContext& context) mutable {
    if (settings.stretch_limit.enabled) before = context.fluid.covariance_m2;
    const gaussian::CovarianceUpdateReport report = gaussian::update_covariances(
        context.fluid, context.neighbors, context.kernel, context.dt_s, settings);
    const std::size_t limited = gaussian::limit_covariance_stretch(
        context.fluid, before, context.kernel.support_radius_m(), settings.stretch_limit);
    context.stats.stretch_limited = static_cast<long>(limited);
    if (report.singular > 0)
      std::fprintf(stderr,
                   "warning: step %ld: covariance step matrix singular for %zu particles (first: "
                   "particle %u); their Sigma was kept\n",
                   context.step, report.singular, *report.first_singular_particle);
  };
}

}  // namespace gsph::sim
