#include "validation/free_fall.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "io/case_reader.h"
#include "sim/simulation.h"
#include "sph/time_step.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"

namespace gsph::validation {

FreeFallMetrics measure_free_fall(double position_jitter_m) {
  // --set cannot index into arrays: replace the one block with its jittered copy.
  const sim::CaseSettings shipped = load_shipped_case("free_fall");
  GSPH_CHECK(shipped.fluid_blocks.size() == 1, "cases/free_fall.json has one block");
  sim::FluidBlockSettings block = shipped.fluid_blocks[0];
  block.position_jitter_m = position_jitter_m;
  std::vector<sim::FluidBlockSettings> blocks{block};
  nlohmann::json array = nlohmann::json::array();
  for (auto& b : blocks) array.push_back(io::write_settings(b));
  const sim::CaseSettings settings = load_shipped_case("free_fall", {"fluid_blocks=" + array.dump()});
  sim::Simulation simulation(settings, ensemble_start(settings));
  const Vec3 x0 = centre_of_mass_m(simulation.fluid());
  const Vec3 v0 = settings.fluid_blocks.at(0).velocity_m_s;
  const Vec3 g = settings.gravity_m_s2;
  const double dt = settings.time.step.dt_s;
  FreeFallMetrics m;
  long steps = 0;
  while (simulation.time_s() < settings.time.end_time_s * (1 - 1e-12)) {
    simulation.step();
    ++steps;
    const ParticleSet& fluid = simulation.fluid();
    const double total_mass = total_mass_kg(fluid);
    Vec3 momentum = Vec3::Zero();
    for (std::size_t i = 0; i < fluid.size(); ++i) momentum += fluid.mass_kg[i] * fluid.velocity_m_s[i];
    const Vec3 v_com = momentum / total_mass;
    double relative2 = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i)
      relative2 += fluid.mass_kg[i] * (fluid.velocity_m_s[i] - v_com).squaredNorm();
    m.max_rms_relative_speed_m_s = std::max(m.max_rms_relative_speed_m_s, std::sqrt(relative2 / total_mass));
    m.com_speed_m_s = v_com.norm();
  }
  const double n = static_cast<double>(steps);
  const double t = n * dt;
  // Symplectic Euler: v_k = v0 + k dt g, x_N = x0 + dt sum_{k=1..N} v_k = x0 + N dt v0 + g dt^2 N(N+1)/2.
  const Vec3 discrete = x0 + n * dt * v0 + g * dt * dt * n * (n + 1) / 2;
  const Vec3 continuous = x0 + v0 * t + g * t * t / 2;
  const Vec3 com = centre_of_mass_m(simulation.fluid());
  m.discrete_trajectory_error = (com - discrete).norm() / (discrete - x0).norm();
  m.first_order_ratio = (com - continuous).norm() / (g.norm() * dt * t / 2);
  return m;
}

// The CFL step in free fall. The step rule predicts each particle's end-of-step speed as
// |v + dt_prev a| (sph/time_step.cpp); falling and speeding up, dt <= dt_prev, so the prediction
// bounds the realised |v + dt g| and no step needs a retake. The margin is (dt g / |v|)^2, at least
// 1.2e-6 here: a step rule whose constant is too large by more than that is retaken every step.
CflFallMetrics measure_cfl_free_fall() {
  const sim::CaseSettings shipped = load_shipped_case("free_fall");
  sim::FluidBlockSettings block = shipped.fluid_blocks.at(0);
  block.velocity_m_s = Vec3(0, 0, -5);  // above 0.4 * 2r / max_dt = 4 m/s: the CFL bound binds
  nlohmann::json array = nlohmann::json::array({io::write_settings(block)});
  const sim::CaseSettings settings = load_shipped_case(
      "free_fall", {"fluid_blocks=" + array.dump(), "time.mode=cfl", "time.max_dt_s=1e-3", "time.end_time_s=0.1"});
  sim::Simulation simulation(settings, ensemble_start(settings));
  CflFallMetrics m;
  while (simulation.time_s() < settings.time.end_time_s * (1 - 1e-12)) {
    const sim::StepStats& stats = simulation.step();
    ++m.steps;
    m.retakes += stats.step_retries;
    m.cfl_limited_steps += stats.dt_s < settings.time.step.max_dt_s ? 1 : 0;
    m.max_cfl_over_bound = std::max(m.max_cfl_over_bound, stats.cfl_number / sph::cfl_bound(settings.time.step));
  }
  return m;
}

CaseResult run_free_fall(const CaseOptions&) {
  CaseResult r;
  r.name = "free_fall";
  const sim::CaseSettings settings = load_shipped_case("free_fall");
  const double dt = settings.time.step.dt_s;
  const double spacing = 2 * settings.fluid.particle_radius_m;
  const FreeFallMetrics lattice = measure_free_fall(0.0);
  r.at_most_round_off("lattice.discrete_trajectory_error", lattice.discrete_trajectory_error, 1e-9,
            "internal forces cancel pairwise; 1e-9 relative (docs/validation.md#free_fall)");
  // x_N - (x0 + v0 t + g t^2/2) = g dt t / 2 for symplectic Euler: ratio 1 (first order). Implied
  // by the discrete trajectory row above (the same closed form), so reported.
  r.report("lattice.first_order_deviation_over_g_dt_t_half", lattice.first_order_ratio,
           "symplectic Euler's x_N - x(t) = g dt t / 2: 1 (follows from the trajectory row)");
  // On the exact lattice every density is below rho0 (lattice sum 1 - 2.8e-5, kernel_moments) and
  // all velocities are equal, so a Galilean-invariant solver sees zero error and applies nothing:
  // the relative motion is round-off of the uniform velocity only, ~1e-16 |v| per step over 200
  // steps. A density rate, viscosity or boundary term that reads a particle's absolute velocity
  // instead of v_i - v_j gives the falling block's faces a compression and a push.
  r.at_most_round_off("lattice.max_rms_speed_relative_to_com_m_s", lattice.max_rms_relative_speed_m_s,
            1e-12 * (lattice.com_speed_m_s + 1.0),
            "Galilean invariance: a uniformly moving lattice below rho0 feels no force; catches "
            "absolute instead of relative velocities in a pair term (docs/validation.md#free_fall)");
  // Jittered start (the paper's "mild free-fall jitter"): +-0.05 spacing per coordinate. The
  // density solve removes the overlap of a displaced particle within one step, so its speed is at
  // most its displacement sqrt(3) j per dt; after that no force acts on an unconfined block.
  const double jitter = 0.05 * spacing;
  const FreeFallMetrics jittered = measure_free_fall(jitter);
  r.at_most_round_off("jittered.discrete_trajectory_error", jittered.discrete_trajectory_error, 1e-9,
            "internal forces cancel pairwise; 1e-9 relative (docs/validation.md#free_fall)");
  r.at_most("jittered.max_rms_speed_relative_to_com_m_s", jittered.max_rms_relative_speed_m_s,
            std::sqrt(3.0) * jitter / dt,
            "derivation: overlap removed within one step, speed <= sqrt(3) jitter / dt");
  const CflFallMetrics cfl = measure_cfl_free_fall();
  r.at_least("cfl.cfl_limited_step_fraction", double(cfl.cfl_limited_steps) / double(cfl.steps), 1,
             "premise: from 5 m/s down every step is below max_dt = 1e-3 s (the bound binds above 4 m/s)");
  r.at_most("cfl.retaken_attempts", double(cfl.retakes), 0,
            "derivation: in free fall the step rule's predicted speed |v + dt_prev g| bounds the realised "
            "|v + dt g| (margin (dt g / v)^2, at least 1.2e-6 here); catches a step constant too large by more "
            "(docs/validation.md#free_fall)");
  r.report("cfl.steps", double(cfl.steps), "CFL steps to 0.1 s");
  r.report("cfl.max_cfl_number_over_bound", cfl.max_cfl_over_bound, "accepted steps");
  return r;
}

}  // namespace gsph::validation
