// refinement_covariance: the covariance integrators under time-step refinement (rigid rotation).
#include <string>

#include "validation/covariance_rotation.h"
#include "validation/refinement.h"
#include "validation/refinement_cases.h"

namespace gsph::validation {

CaseResult run_refinement_covariance(const CaseOptions& options) {
  CaseResult r;
  r.name = "refinement_covariance";
  const double t_end_s = 1.0;  // omega t = 1 rad
  struct Integrator {
    gaussian::CovarianceIntegrator integrator;
    const char* name;
    double order;
    const char* why;
  };
  for (const Integrator& it :
       {Integrator{gaussian::CovarianceIntegrator::implicit_euler, "implicit_euler", 1,
                   "implicit Euler is first order"},
        Integrator{gaussian::CovarianceIntegrator::cayley, "cayley", 2,
                   "the Cayley (implicit midpoint) step is second order"}}) {
    RefinementStudy study;
    study.quantity = std::string(it.name) + ".rotation_error";
    study.resolution_name = "dt_s";
    for (int n : {50, 100, 200, 400})
      study.points.push_back({t_end_s / n, error_vs_exact_rotation(it.integrator, t_end_s / n, n)});
    study.expected_order = it.order;
    study.band = 0.05;
    study.expected_source = it.why;
    study.band_source = "the error's next term is O(omega dt) <= 0.02 of the leading one at the "
                        "coarsest dt, which moves the slope by less than 0.05";
    add_refinement(r, study, options.report_dir);
  }
  // Simple shear has L^2 = 0: (I - dt L)^-1 = I + dt L = exp(dt L), so every integrator is exact
  // there (covariance_shear) and has no order to fit.
  return r;
}

}  // namespace gsph::validation
