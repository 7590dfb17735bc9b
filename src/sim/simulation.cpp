#include "sim/simulation.h"

#include <chrono>

#include "core/errors.h"

#include "sim/covariance_hook.h"
#include "sim/initial_state.h"
#include "reference/direct_density_solve.h"
#include "sph/advect.h"
#include "sph/boundary_aabb.h"
#include "sph/boundary_hydrostatic.h"
#include "sph/density_and_factor.h"
#include "sph/density_solve.h"
#include "sph/forces.h"
#include "sph/state_errors.h"
#include "sph/time_step.h"

namespace gsph::sim {

namespace {
// Adds the wall time since the previous lap to a stage's total.
class StageClock {
 public:
  void lap(double& stage_total_s) {
    const auto now = std::chrono::steady_clock::now();
    stage_total_s += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

Simulation::Simulation(const CaseSettings& settings)
    : Simulation(settings, make_fluid_blocks(settings)) {}

Simulation::Simulation(const CaseSettings& settings, ParticleSet fluid)
    : settings_(settings),
      kernel_(settings.fluid.kernel, support_radius_m(settings.fluid)),
      fluid_(std::move(fluid)) {
  const double mass = particle_mass_kg(settings_.fluid);
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    fluid_.mass_kg[i] = mass;
    fluid_.density_kg_m3[i] = settings_.fluid.rest_density_kg_m3;
  }
  previous_dt_s_ = settings_.time.step.dt_s;
  set_up_boundary();
  if (settings_.covariance.enabled) post_step_hooks.push_back(covariance_update_hook(settings_.covariance));
}

void Simulation::set_up_boundary() {
  const BoundarySettings& b = settings_.boundary;
  if (b.model != BoundaryModel::akinci2012) return;
  const double r = settings_.fluid.particle_radius_m;
  sph::sample_container_walls(boundary_, b.box_min_m, b.box_max_m, r, b.akinci2012);
  for (const StaticBoxSettings& box : b.static_boxes)
    sph::sample_solid_box(boundary_, box.min_m, box.max_m, r, b.akinci2012);
  sph::finalize_boundary(boundary_, kernel_, settings_.fluid.rest_density_kg_m3,
                         b.akinci2012.volume, r);
}

const StepStats& Simulation::step() {
  const FluidSettings& fluid = settings_.fluid;
  const double rho0 = fluid.rest_density_kg_m3;
  const double r = fluid.particle_radius_m;
  StepStats stats;
  stats.step = step_ + 1;

  // BK17 Algorithm 1: neighbours, densities and factors of the current positions exist already
  // (computed at the end of the previous step, or here for the first step / after a restore).
  if (!geometry_valid_) refresh_geometry();
  StageClock clock;
  const sph::StepPairs pairs = step_pairs();
  sph::compute_non_pressure_accelerations(fluid_, pairs, settings_.gravity_m_s2,
                                          fluid.kinematic_viscosity_m2_s, kernel_.support_radius_m(),
                                          accel_);
  if (mirrored_wall_pressure())
    sph::add_wall_hydrostatic_accelerations(fluid_, pairs, boundary_.position_m,
                                            settings_.gravity_m_s2, accel_);
  const double dt = sph::choose_time_step(settings_.time.step, fluid_, accel_, previous_dt_s_, r);
  sph::predict_velocities(fluid_, accel_, dt);
  sph::apply_xsph(fluid_, pairs, kernel_, fluid.xsph_factor, xsph_scratch_);
  clock.lap(stage_times_.non_pressure_forces_s);
  for (const PreDensitySolveHook& hook : pre_density_solve_hooks)
    hook({fluid_, pairs, factor_, dt, step_ + 1});
  clock.lap(stage_times_.other_s);
  if (settings_.solver.pressure == PressureSolver::direct)
    stats.density = reference::solve_density_direct(fluid_, pairs, dt, rho0, settings_.solver.direct);
  else
    stats.density = sph::solve_density(fluid_, pairs, factor_, dt, rho0, settings_.solver.density,
                                       scratch_);
  clock.lap(stage_times_.density_solve_s);
  sph::advect_positions(fluid_, dt);
  const BoundarySettings& b = settings_.boundary;
  if (b.model == BoundaryModel::aabb)
    sph::apply_aabb_boundary(fluid_, b.box_min_m, b.box_max_m, r, b.aabb);
  if (b.model == BoundaryModel::akinci2012 && b.akinci2012.clamp_to_box)
    sph::apply_aabb_boundary(fluid_, b.box_min_m, b.box_max_m, 0.0, sph::AabbBoundarySettings{});
  clock.lap(stage_times_.advect_s);
  if (spatial_reorder_interval_steps > 0 && (step_ + 1) % spatial_reorder_interval_steps == 0) {
    // The grid's cell order: neighbours then sit in a few contiguous index ranges (cache locality
    // of every gather over the lists).
    neighbors_.fluid_grid.build(fluid_.position_m, kernel_.support_radius_m());
    fluid_.permute(neighbors_.fluid_grid.sorted_indices());
  }
  clock.lap(stage_times_.neighbor_search_s);
  // New positions: neighbours, densities, factors (BK17 Algorithm 1, lines 9-11), then the
  // divergence-free solve gives the step's final velocities (line 12).
  refresh_geometry();
  clock = StageClock{};
  stats.divergence = sph::solve_divergence(fluid_, pairs, factor_, dt, rho0,
                                           settings_.solver.divergence, scratch_);
  clock.lap(stage_times_.divergence_solve_s);
  sph::pressure_of_step(fluid_);
  stats.after_step = sph::measure_state_errors(fluid_, step_pairs(), dt, rho0);

  ++step_;
  time_s_ += dt;
  previous_dt_s_ = dt;
  stats.time_s = time_s_;
  stats.dt_s = dt;
  stats.max_speed_m_s = sph::max_speed_m_s(fluid_);
  stats.cfl_number = sph::cfl_number(stats.max_speed_m_s, dt, r);
  last_ = stats;

  const bool has_box = b.model != BoundaryModel::none;
  check_divergence(guard_, settings_.guard, step_, fluid_, has_box ? &b.box_min_m : nullptr,
                   has_box ? &b.box_max_m : nullptr, stats.density,
                   {settings_.solver.density.max_iterations,
                    settings_.solver.density.max_density_error_percent},
                   stats.divergence,
                   {settings_.solver.divergence.max_iterations,
                    settings_.solver.divergence.max_divergence_error_percent});
  clock.lap(stage_times_.other_s);
  const PostStepContext context{fluid_, neighbors_, pairs_, kernel_, dt, step_, time_s_, last_};
  for (const PostStepHook& hook : post_step_hooks) hook(context);
  clock.lap(stage_times_.post_step_hooks_s);
  return last_;
}

bool Simulation::mirrored_wall_pressure() const {
  return settings_.boundary.model == BoundaryModel::akinci2012 &&
         settings_.boundary.akinci2012.pressure == sph::BoundaryPressure::mirrored_hydrostatic;
}

sph::StepPairs Simulation::step_pairs() const {
  return {neighbors_, pairs_, boundary_.mass_kg, mirrored_wall_pressure() ? 2.0 : 1.0};
}

void Simulation::refresh_geometry() {
  StageClock clock;
  sph::update_neighbors(neighbors_, fluid_.position_m, boundary_.size() > 0 ? &boundary_.grid : nullptr,
                        boundary_.position_m, kernel_.support_radius_m());
  sph::compute_pair_kernels(pairs_, kernel_, fluid_.position_m, fluid_.mass_kg, boundary_.position_m,
                            neighbors_);
  clock.lap(stage_times_.neighbor_search_s);
  sph::compute_density_and_factor(fluid_, step_pairs(), factor_);  // BK17 Eq. 11
  clock.lap(stage_times_.density_and_factor_s);
  geometry_valid_ = true;
}

void Simulation::compute_current_geometry() {
  if (!geometry_valid_) refresh_geometry();
}

void Simulation::restore_state(SimulationState state) {
  GSPH_CHECK(state.fluid.size() == fluid_.size() || fluid_.size() == 0,
             "a checkpoint of this case has as many particles as the case creates");
  fluid_ = std::move(state.fluid);
  time_s_ = state.time_s;
  previous_dt_s_ = state.previous_dt_s;
  step_ = state.step;
  guard_ = state.guard;
  geometry_valid_ = false;  // lists and densities follow from the restored positions
}

}  // namespace gsph::sim
