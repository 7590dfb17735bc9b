#include "app/validate_command.h"

#include <filesystem>
#include <iostream>

#include "core/errors.h"
#include "validation/case_result.h"

namespace gsph::app {

int run_validate(const ValidateOptions& options) {
  const auto& cases = validation::all_cases();
  std::vector<const validation::CaseEntry*> chosen;
  for (const std::string& name : options.names) {
    const validation::CaseEntry* found = nullptr;
    for (const auto& c : cases)
      if (c.name == name) found = &c;
    if (found == nullptr) {
      std::string known;
      for (const auto& c : cases) known += (known.empty() ? "" : ", ") + c.name;
      throw InputError("gsph validate", "NAME", "one of " + known, name);
    }
    chosen.push_back(found);
  }
  if (chosen.empty())
    for (const auto& c : cases) chosen.push_back(&c);
  if (!options.report_dir.empty()) std::filesystem::create_directories(options.report_dir);
  bool all_passed = true;
  for (const validation::CaseEntry* c : chosen) {
    validation::CaseResult result;
    try {
      result = c->run({options.report_dir});
    } catch (const DivergenceError& e) {
      // A solver change that makes a case blow up is a failed check, and the other cases still run.
      result = {};
      result.name = c->name;
      result.at_least("ran_to_its_end", 0, 1, "the case's simulation did not diverge");
      result.notes.push_back(e.what());
    }
    all_passed = all_passed && result.passed();
    if (options.json)
      std::cout << validation::to_json_line(result) << std::endl;
    else
      std::cout << validation::to_text(result) << std::endl;
  }
  return all_passed ? 0 : 1;
}

}  // namespace gsph::app
