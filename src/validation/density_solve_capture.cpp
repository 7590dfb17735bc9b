#include "validation/density_solve_capture.h"

#include "sim/simulation.h"
#include "validation/ensemble.h"

namespace gsph::validation {

CapturedDensitySolve capture_density_solve(const sim::CaseSettings& settings, double time_s) {
  sim::Simulation simulation(settings, ensemble_start(settings));
  CapturedDensitySolve captured;
  captured.rest_density_kg_m3 = settings.fluid.rest_density_kg_m3;
  bool done = false;
  double start_time = 0;
  simulation.pre_density_solve_hooks.push_back([&](const sim::DensitySolveContext& c) {
    if (done || start_time < time_s) return;
    captured.fluid = c.fluid;
    captured.neighbors = c.pairs.neighbors;
    captured.kernels = c.pairs.kernels;
    captured.boundary_mass_kg.assign(c.pairs.boundary_mass_kg.begin(), c.pairs.boundary_mass_kg.end());
    captured.boundary_pressure_factor = c.pairs.boundary_pressure_factor;
    captured.factor = c.factor;
    if (simulation.boundary() != nullptr) captured.boundary_position_m = simulation.boundary()->position_m;
    captured.support_radius_m = simulation.kernel().support_radius_m();
    captured.dt_s = c.dt_s;
    captured.time_s = start_time;
    done = true;
  });
  while (!done) {
    start_time = simulation.time_s();
    simulation.step();
  }
  return captured;
}

}  // namespace gsph::validation
