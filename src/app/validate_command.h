// `gsph validate [NAME...] [--json] [--report DIR] [--ensemble N] [--baseline FILE
// [--accept-dropped CASE.METRIC]... [--fail-fast]]`: runs validation cases; exit 1 if a check fails
// in any member, or with --baseline if the comparison has a REGRESSION or a FLAKY check.
#pragma once
#include <string>
#include <vector>

namespace gsph::app {

struct ValidateOptions {
  std::vector<std::string> names;  // empty = every case
  bool json = false;
  std::string report_dir;
  // Perturbed members per case (docs/validation.md#noise-bands); -1: none, or with --baseline the
  // baseline case's own count.
  int ensemble = -1;
  std::string baseline_file;                // compare every metric with this `--json` output
  std::vector<std::string> accept_dropped;  // CASE.METRIC: checks this change removes or demotes
  int member = 0;  // run only noise-ensemble member K (starts moved by 1e-9 spacing, seed K)
  bool list = false;  // print the chosen cases (default: the default run) and exit
  bool fail_fast = false;  // with --baseline: stop at the first member that fails the gate for sure
};

int run_validate(const ValidateOptions& options);

}  // namespace gsph::app
