#include "validation/momentum.h"

#include <cmath>

#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"

namespace gsph::validation {

namespace {
Vec3 linear_momentum(const ParticleSet& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass_kg[i] * p.velocity_m_s[i];
  return sum;
}
Vec3 angular_momentum(const ParticleSet& p) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += p.mass_kg[i] * p.position_m[i].cross(p.velocity_m_s[i]);
  return sum;
}
}  // namespace

MomentumMetrics measure_momentum() {
  const sim::CaseSettings settings = load_shipped_case("momentum");
  sim::Simulation simulation(settings, ensemble_start(settings));
  const ParticleSet& fluid = simulation.fluid();
  const Vec3 centre = centre_of_mass_m(fluid);
  double scale = 0, angular_scale = 0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    scale += fluid.mass_kg[i] * fluid.velocity_m_s[i].norm();
    angular_scale += fluid.mass_kg[i] * (fluid.position_m[i] - centre).norm() * fluid.velocity_m_s[i].norm();
  }
  MomentumMetrics m;
  Vec3 previous = linear_momentum(fluid);
  const Vec3 angular0 = angular_momentum(fluid);
  while (simulation.time_s() < settings.time.end_time_s * (1 - 1e-12)) {
    simulation.step();
    const Vec3 p = linear_momentum(simulation.fluid());
    m.max_momentum_change_per_step = std::max(m.max_momentum_change_per_step, (p - previous).norm() / scale);
    previous = p;
  }
  m.angular_momentum_drift = (angular_momentum(simulation.fluid()) - angular0).norm() / angular_scale;
  return m;
}

CaseResult run_momentum(const CaseOptions&) {
  CaseResult r;
  r.name = "momentum";
  const MomentumMetrics m = measure_momentum();
  r.at_most("max_momentum_change_per_step_over_sum_m_abs_v", m.max_momentum_change_per_step, 1e-12,
            "pairwise-symmetric forces conserve momentum; 1e-12 of sum m|v| per step "
            "(docs/validation.md#momentum)");
  r.report("angular_momentum_drift_over_sum_m_r_v", m.angular_momentum_drift,
           "SPH pressure and viscosity forces along x_ij conserve L; XSPH does not exactly");
  return r;
}

}  // namespace gsph::validation
