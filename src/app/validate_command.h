// `gsph validate [NAME...] [--json] [--report DIR]`: runs validation cases, exit 1 if any fails.
#pragma once
#include <string>
#include <vector>

namespace gsph::app {

struct ValidateOptions {
  std::vector<std::string> names;  // empty = every case
  bool json = false;
  std::string report_dir;
};

int run_validate(const ValidateOptions& options);

}  // namespace gsph::app
