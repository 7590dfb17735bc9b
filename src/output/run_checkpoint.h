// What a run keeps in its archive so that `gsph run --resume DIR` continues bitwise identically:
// the simulation's state (every particle field, time, step, last dt, guard counters), the run
// loop's frame bookkeeping, and the statistics so far (as tables).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "io/run_archive.h"
#include "sim/frame_sink.h"
#include "sim/run_case.h"
#include "sim/simulation.h"

namespace gsph::output {

io::Checkpoint make_checkpoint(const sim::Simulation& simulation, const sim::RunLoopState& loop);
// Restores the simulation and returns the run loop's state.
sim::RunLoopState restore_checkpoint(sim::Simulation& simulation, const io::Checkpoint& checkpoint);

// stats.csv's columns as a table, and back (histories are not part of the table).
io::Table stats_table(const std::vector<sim::StepStats>& steps);
std::vector<sim::StepStats> steps_from_table(const io::Table& table, const std::string& file);
std::map<long, io::Table> history_tables(const std::vector<sim::ResidualHistory>& histories);
sim::ResidualHistory history_from_table(long step, const io::Table& table, const std::string& file);

// Restores the simulation from run_dir/run.h5's checkpoint and reads the statistics and residual
// histories up to it: where `gsph run --resume` continues. InputError for an unusable archive.
sim::ResumePoint resume_from_archive(const std::string& run_dir, sim::Simulation& simulation);

}  // namespace gsph::output
