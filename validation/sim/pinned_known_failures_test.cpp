// The known failures, run in CI with their figures pinned (validation/data/known_failure_pins.json,
// docs/validation.md#known-failure-pins): each still fails, and no pinned figure got worse than
// its pin by more than its band. A fix that makes one pass fails here: take its label off.
#include <gtest/gtest.h>

#include "validation/cases/expect_case.h"
#include "validation/known_failure_pins.h"

namespace gsph::validation {
namespace {

void expect_as_pinned(const std::string& case_name) {
  const std::vector<CasePins> all =
      read_known_failure_pins(std::string(GSPH_SOURCE_DIR) + "/validation/data/known_failure_pins.json");
  const CasePins* pins = nullptr;
  for (const CasePins& p : all)
    if (p.case_name == case_name) pins = &p;
  ASSERT_NE(pins, nullptr) << case_name << " has no pins";
  const CaseEntry* entry = nullptr;
  for (const CaseEntry& c : all_cases())
    if (c.name == case_name) entry = &c;
  ASSERT_NE(entry, nullptr) << case_name << " is not a registered case";
  const CaseResult run = run_case_guarded(*entry, {});
  std::cout << to_text(run);
  expect_in_committed_baseline(run);
  expect_all_metrics_pass(judge_known_failure(run, *pins));
}

TEST(PinnedKnownFailure, HydrostaticWater) { expect_as_pinned("hydrostatic_water"); }
TEST(PinnedKnownFailure, HydrostaticDefaultConfiguration) {
  expect_as_pinned("hydrostatic_default_configuration");
}
TEST(PinnedKnownFailure, HydrostaticPaperConfiguration) {
  expect_as_pinned("hydrostatic_paper_configuration");
}
TEST(PinnedKnownFailure, HydrostaticEnsemble) { expect_as_pinned("hydrostatic_ensemble"); }
TEST(PinnedKnownFailure, DamBreakPaperConfiguration) { expect_as_pinned("dam_break_paper_configuration"); }

}  // namespace
}  // namespace gsph::validation
