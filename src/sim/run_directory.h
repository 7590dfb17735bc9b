// The run directory (docs/design.md#run-directory): case.json (the effective case), stats.csv (one
// row per step), residual_history.csv (per-iteration errors of the recorded steps) and
// summary.json. Every file is rewritten atomically, so a run stopped at any moment leaves complete
// files of what was done.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/frame_sink.h"

namespace gsph::sim {

// Creates the directory (and parents) and writes case.json; InputError if that is not possible.
void open_run_directory(const std::string& run_dir, const nlohmann::json& effective_case);

// stats.csv's columns (also those of the run archive's /stats table): the solves' predicted errors
// and the errors measured on the state each step left.
const std::vector<std::string>& stats_columns();
// One step as a row of stats_columns(), and back.
std::vector<double> stats_row(const StepStats& step);
StepStats step_from_stats_row(const std::vector<double>& row);

// stats.csv: a header of stats_columns(), then one row per step.
std::string stats_csv(const RunRecord& record);
// residual_history.csv: step,solve,iteration,error_percent (iteration 1 = after the first).
std::string residual_history_csv(const RunRecord& record);

// Rewrites stats.csv, residual_history.csv and summary.json from the record.
void write_run_files(const std::string& run_dir, const RunRecord& record);

}  // namespace gsph::sim
