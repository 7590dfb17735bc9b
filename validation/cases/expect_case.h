// GoogleTest glue: run a validation case, print its table, write its CSV into the build tree and
// fail the test for every check that is over its limit (reported rows have no limit to pass), and
// for every row of a case of `gsph validate`'s default run that the committed baseline
// results/validation/metrics.jsonl lacks (a new row joins the baseline in the same change;
// docs/validation.md#baseline).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "core/errors.h"
#include "validation/baseline_file.h"
#include "validation/case_result.h"

namespace gsph::validation {

inline std::string build_report_dir() {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/validation_reports";
  std::filesystem::create_directories(dir);
  return dir;
}

// The committed baseline covers every row of this case (when it is one of the default run).
inline void expect_in_committed_baseline(const CaseResult& result) {
  bool in_default_run = false;
  for (const CaseEntry& c : all_cases()) in_default_run = in_default_run || (c.name == result.name && c.in_default_run);
  // A run that diverged has only its ran_to_its_end row (its failure is that check's).
  for (const Metric& m : result.metrics)
    if (m.name == "ran_to_its_end") return;
  if (!in_default_run) return;
  const std::string path = std::string(GSPH_SOURCE_DIR) + "/results/validation/metrics.jsonl";
  Baseline committed;
  try {
    committed = read_baseline(path);
  } catch (const InputError& e) {
    FAIL() << e.what();
  }
  for (const std::string& gap : coverage_gaps(result, committed))
    ADD_FAILURE() << "results/validation/metrics.jsonl does not cover " << gap << ": regenerate it with "
                  << kRegenerateBaseline << " (docs/validation.md#baseline)";
}

inline void expect_all_metrics_pass(const CaseResult& result) {
  std::cout << to_text(result);
  const bool has_check = std::any_of(result.metrics.begin(), result.metrics.end(),
                                     [](const Metric& m) { return m.is_check(); });
  ASSERT_TRUE(has_check) << result.name << " produced no check";
  for (const Metric& m : result.metrics) {
    if (!m.is_check()) continue;
    EXPECT_TRUE(m.passed()) << result.name << ": " << m.name << " = " << m.value
                            << " violates its limit " << m.limit << " (" << m.source << ")";
  }
  expect_in_committed_baseline(result);
}

}  // namespace gsph::validation
