// GoogleTest glue: run a validation case, print its table, write its CSV into the build tree and
// fail the test for every check that is over its limit (reported rows have no limit to pass).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "validation/case_result.h"

namespace gsph::validation {

inline std::string build_report_dir() {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/validation_reports";
  std::filesystem::create_directories(dir);
  return dir;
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
}

}  // namespace gsph::validation
