#include "app/run_command.h"

#include <cstdio>
#include <filesystem>

#include "sim/case_settings.h"
#include "sim/run_case.h"
#include "sim/simulation.h"

namespace gsph::app {

int run_run(const RunCommandOptions& options) {
  nlohmann::json effective;
  const sim::CaseSettings settings = sim::load_case(options.case_file, options.overrides, &effective);
  const std::string run_dir =
      options.output_dir.empty()
          ? "runs/" + std::filesystem::path(options.case_file).stem().string()
          : options.output_dir;
  sim::Simulation simulation(settings);
  // Frame sinks (VTK, HDF5, PNG) are created here from the case's output settings and passed in
  // run_options.sinks; post-step hooks (covariance update) are appended to
  // simulation.post_step_hooks before the run starts.
  sim::RunOptions run_options;
  run_options.run_dir = run_dir;
  run_options.show_progress = !options.quiet;
  std::fprintf(stderr, "%s: %zu fluid particles, %zu boundary particles -> %s\n",
               options.case_file.c_str(), simulation.fluid().size(),
               simulation.boundary() ? simulation.boundary()->size() : 0, run_dir.c_str());
  const sim::RunRecord record = sim::run_simulation(simulation, effective, run_options);
  std::printf("%s\n", record.summary.dump(2).c_str());
  return 0;
}

}  // namespace gsph::app
