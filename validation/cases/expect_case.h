// GoogleTest glue: run a validation case, print its table, write its CSV into the build tree and
// fail the test for every metric that is over its limit.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "validation/cases/case_result.h"

namespace gsph::validation {

inline std::string build_report_dir() {
  const std::string dir = std::string(GSPH_BINARY_DIR) + "/validation_reports";
  std::filesystem::create_directories(dir);
  return dir;
}

inline void expect_all_metrics_pass(const CaseResult& result) {
  std::cout << to_text(result);
  ASSERT_FALSE(result.metrics.empty()) << result.name << " produced no metrics";
  for (const Metric& m : result.metrics)
    EXPECT_TRUE(m.passed()) << result.name << ": " << m.name << " = " << m.value
                            << " violates its limit " << m.limit << " (" << m.source << ")";
}

}  // namespace gsph::validation
