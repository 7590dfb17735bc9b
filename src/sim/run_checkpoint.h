// What a run keeps in its archive so that `gsph run --resume DIR` continues bitwise identically:
// the simulation's state (every particle field, time, step, last dt, guard counters), the run
// loop's frame bookkeeping, and the statistics so far (as tables).
#pragma once
#include <map>

#include "io/run_archive.h"
#include "sim/frame_sink.h"
#include "sim/simulation.h"

namespace gsph::sim {

struct RunLoopState {
  int frames_written = 0;
  double next_frame_time_s = 0;
};

io::Checkpoint make_checkpoint(const Simulation& simulation, const RunLoopState& loop);
// Restores the simulation and returns the run loop's state.
RunLoopState restore_checkpoint(Simulation& simulation, const io::Checkpoint& checkpoint);

// stats.csv's columns as a table, and back (histories are not part of the table).
io::Table stats_table(const std::vector<StepStats>& steps);
std::vector<StepStats> steps_from_table(const io::Table& table, const std::string& file);
std::map<long, io::Table> history_tables(const std::vector<ResidualHistory>& histories);
ResidualHistory history_from_table(long step, const io::Table& table, const std::string& file);

}  // namespace gsph::sim
