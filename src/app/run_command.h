// `gsph run CASE.json [-o DIR] [--set key.path=value]...`: loads a case, runs it and writes the
// run directory (design.md). Bad case files: InputError (exit 2); a diverged run: exit 3.
#pragma once
#include <string>
#include <vector>

namespace gsph::app {

struct RunCommandOptions {
  std::string case_file;
  std::string output_dir;               // default: runs/<case file stem>
  std::vector<std::string> overrides;   // "key.path=value"
  bool quiet = false;                   // no progress line
};

int run_run(const RunCommandOptions& options);

}  // namespace gsph::app
