// The run loop of `gsph run`: steps a Simulation to the case's end time, hands frames to the
// sinks, keeps the per-step statistics and writes the run directory; shows progress.
#pragma once
#include <string>
#include <vector>

#include "sim/frame_sink.h"
#include "sim/simulation.h"

namespace gsph::sim {

struct RunOptions {
  std::string run_dir;              // empty: write no files (sinks still get frames)
  std::vector<FrameSink*> sinks;    // not owned; called in order
  bool show_progress = true;        // progress line on stderr
  bool write_archive = true;        // run.h5 (+ run_frames/) with a checkpoint at every frame
  bool resume = false;              // continue from run_dir/run.h5's checkpoint
  bool handle_interrupts = false;   // SIGINT/SIGTERM: checkpoint, status "interrupted", stop
};

// Runs until settings().time.end_time_s. On DivergenceError the files and sinks are finished with
// status "diverged" in summary.json and the error is rethrown (exit code 3). With resume, the
// simulation is restored from the archive's checkpoint first and the run continues bitwise as if
// it had never stopped. An interrupt (see RunOptions) ends the run early with
// summary["status"] == "interrupted" after writing a checkpoint.
RunRecord run_simulation(Simulation& simulation, const nlohmann::json& effective_case,
                         const RunOptions& options);

}  // namespace gsph::sim
