// The run directory (docs/design.md#run-directory): case.json (the effective case), stats.csv (one
// row per step), residual_history.csv (per-iteration errors of the recorded steps) and
// summary.json. Every file is rewritten atomically, so a run stopped at any moment leaves complete
// files of what was done.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sim/frame_sink.h"

namespace gsph::sim {

// Creates the directory (and parents) and writes case.json; InputError if that is not possible.
void open_run_directory(const std::string& run_dir, const nlohmann::json& effective_case);

// stats.csv: the columns of the archive's /stats table (sim/run_checkpoint.cpp), one row per step;
// the solves' predicted errors and the errors measured on the state each step left.
std::string stats_csv(const RunRecord& record);
// residual_history.csv: step,solve,iteration,error_percent (iteration 1 = after the first).
std::string residual_history_csv(const RunRecord& record);

// Rewrites stats.csv, residual_history.csv and summary.json from the record.
void write_run_files(const std::string& run_dir, const RunRecord& record);

}  // namespace gsph::sim
