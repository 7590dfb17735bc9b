#include "sim/covariance_hook.h"

#include <cstdio>

namespace gsph::sim {

PostStepHook covariance_update_hook(const gaussian::CovarianceSettings& settings) {
  return [settings](const PostStepContext& context) {
    const double h = context.kernel.support_radius_m();
    gaussian::CovarianceUpdateReport report;
    // Yu & Turk's Sigma has no memory: the flow update would be overwritten (F is still tracked).
    if (settings.shape.model != gaussian::CovarianceModel::yu_turk || settings.track_deformation)
      report = gaussian::advance_covariances(context.fluid, context.neighbors.fluid,
                                             context.kernels.fluid_grad_w, h, context.dt_s, settings);
    gaussian::apply_covariance_model(context.fluid, context.neighbors.fluid, h, context.dt_s, settings.shape);
    context.stats.stretch_limited = static_cast<long>(report.stretch_limited);
    if (report.singular > 0)
      std::fprintf(stderr,
                   "warning: step %ld: covariance step matrix singular for %zu particles (first: "
                   "particle %u); their Sigma was kept\n",
                   context.step, report.singular, *report.first_singular_particle);
  };
}

}  // namespace gsph::sim
