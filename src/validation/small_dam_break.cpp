#include "validation/small_dam_break.h"

namespace gsph::validation {

sim::CaseSettings small_dam_break_case() {
  sim::CaseSettings s;
  s.fluid.particle_radius_m = 0.005;
  s.time.step.mode = sph::TimeStepMode::cfl;
  s.time.step.dt_s = 1e-3;
  s.time.step.max_dt_s = 2e-3;
  s.boundary.model = sim::BoundaryModel::akinci2012;
  s.boundary.box_min_m = Vec3::Zero();
  s.boundary.box_max_m = Vec3(0.3, 0.05, 0.25);
  sim::FluidBlockSettings block;
  block.min_m = Vec3::Zero();
  block.max_m = Vec3(0.1, 0.05, 0.2);
  s.fluid_blocks = {block};
  return s;
}

}  // namespace gsph::validation
