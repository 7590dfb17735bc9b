#include "sim/run_checkpoint.h"

#include <cmath>

#include "core/errors.h"

namespace gsph::sim {

namespace {
const std::vector<std::string> kStatsColumns = {
    "step", "time_s", "dt_s", "divergence_iterations", "divergence_error_percent",
    "divergence_converged", "density_iterations", "density_error_percent", "density_converged",
    "max_speed_m_s", "cfl_number", "divergence_initial_error_percent",
    "density_initial_error_percent", "density_error_after_step_percent",
    "max_density_error_after_step_percent", "divergence_error_after_step_percent",
    "stretch_limited_gaussians"};
}  // namespace

io::Checkpoint make_checkpoint(const Simulation& simulation, const RunLoopState& loop) {
  const SimulationState state = simulation.save_state();
  io::Checkpoint cp;
  cp.fluid = state.fluid;
  cp.time_s = state.time_s;
  cp.step = state.step;
  cp.frames_written = loop.frames_written;
  cp.scalars = {{"previous_dt_s", state.previous_dt_s},
                {"stalled_density_steps", state.guard.stalled_density_steps},
                {"stalled_divergence_steps", state.guard.stalled_divergence_steps},
                {"next_frame_time_s", loop.next_frame_time_s}};
  return cp;
}

RunLoopState restore_checkpoint(Simulation& simulation, const io::Checkpoint& cp) {
  auto scalar = [&](const char* name) {
    const auto it = cp.scalars.find(name);
    if (it == cp.scalars.end()) throw InputError(std::string("checkpoint: missing value ") + name);
    return it->second;
  };
  SimulationState state;
  state.fluid = cp.fluid;
  state.time_s = cp.time_s;
  state.step = cp.step;
  state.previous_dt_s = scalar("previous_dt_s");
  state.guard.stalled_density_steps = static_cast<int>(scalar("stalled_density_steps"));
  state.guard.stalled_divergence_steps = static_cast<int>(scalar("stalled_divergence_steps"));
  simulation.restore_state(std::move(state));
  return {cp.frames_written, scalar("next_frame_time_s")};
}

io::Table stats_table(const std::vector<StepStats>& steps) {
  io::Table t;
  t.columns = kStatsColumns;
  t.rows.reserve(steps.size());
  for (const StepStats& s : steps)
    t.rows.push_back({static_cast<double>(s.step), s.time_s, s.dt_s,
                      static_cast<double>(s.divergence.iterations), s.divergence.final_error_percent,
                      s.divergence.converged ? 1.0 : 0.0, static_cast<double>(s.density.iterations),
                      s.density.final_error_percent, s.density.converged ? 1.0 : 0.0,
                      s.max_speed_m_s, s.cfl_number, s.divergence.initial_error_percent,
                      s.density.initial_error_percent, s.after_step.mean_compression_percent,
                      s.after_step.max_compression_percent, s.after_step.mean_divergence_percent,
                      static_cast<double>(s.stretch_limited)});
  return t;
}

std::vector<StepStats> steps_from_table(const io::Table& table, const std::string& file) {
  if (table.columns != kStatsColumns)
    throw InputError(file + ": /stats has unexpected columns (an archive of another version?)");
  std::vector<StepStats> steps;
  for (const auto& r : table.rows) {
    StepStats s;
    s.step = std::lround(r[0]);
    s.time_s = r[1];
    s.dt_s = r[2];
    s.divergence.iterations = static_cast<int>(r[3]);
    s.divergence.final_error_percent = r[4];
    s.divergence.converged = r[5] != 0;
    s.density.iterations = static_cast<int>(r[6]);
    s.density.final_error_percent = r[7];
    s.density.converged = r[8] != 0;
    s.max_speed_m_s = r[9];
    s.cfl_number = r[10];
    s.divergence.initial_error_percent = r[11];
    s.density.initial_error_percent = r[12];
    s.after_step.mean_compression_percent = r[13];
    s.after_step.max_compression_percent = r[14];
    s.after_step.mean_divergence_percent = r[15];
    s.stretch_limited = std::lround(r[16]);
    steps.push_back(s);
  }
  return steps;
}

std::map<long, io::Table> history_tables(const std::vector<ResidualHistory>& histories) {
  std::map<long, io::Table> tables;
  for (const ResidualHistory& h : histories) {
    io::Table t{{"solve", "iteration", "error_percent"}, {}};  // solve: 0 divergence, 1 density
    for (std::size_t k = 0; k < h.divergence_error_percent.size(); ++k)
      t.rows.push_back({0.0, static_cast<double>(k + 1), h.divergence_error_percent[k]});
    for (std::size_t k = 0; k < h.density_error_percent.size(); ++k)
      t.rows.push_back({1.0, static_cast<double>(k + 1), h.density_error_percent[k]});
    tables[h.step] = std::move(t);
  }
  return tables;
}

ResidualHistory history_from_table(long step, const io::Table& table, const std::string& file) {
  if (table.columns.size() != 3) throw InputError(file + ": a residual history has unexpected columns");
  ResidualHistory h;
  h.step = step;
  for (const auto& r : table.rows)
    (r[0] == 0 ? h.divergence_error_percent : h.density_error_percent).push_back(r[2]);
  return h;
}

}  // namespace gsph::sim
