// A validation case's outcome: named metrics, each with its limit and the source of that limit.
// Shared by the GoogleTest suites and `gsph validate`, so that both judge by the same table.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace gsph::validation {

enum class Comparison { at_most, at_least, near };

struct Metric {
  std::string name;
  double value = 0;
  double limit = 0;   // at_most: value <= limit; at_least: value >= limit; near: |value-target| <= limit
  double target = 0;  // only for Comparison::near
  Comparison comparison = Comparison::at_most;
  std::string source;  // where the limit comes from
  bool report_only = false;  // a reported number: no limit, never a pass (docs/validation.md)
  double noise_band = -1;    // run-to-run spread from a noise ensemble; < 0 = not measured
  // The exact value is zero (two computations of one quantity compared, a symmetric sum): what
  // the row reads is round-off, so a baseline comparison judges its order of magnitude only
  // (docs/validation.md#baseline).
  bool round_off = false;

  bool is_check() const { return !report_only; }
  // Only for checks: value within the limit (a NaN fails).
  bool passed() const;
};

struct CaseResult {
  std::string name;
  std::vector<Metric> metrics;
  std::vector<std::string> notes;  // extra report lines (e.g. files written)

  // Every check passed (reported rows do not count) and there is at least one check.
  bool passed() const;
  void at_most(std::string metric, double value, double limit, std::string source);
  // at_most for a row whose exact value is zero (Metric::round_off).
  void at_most_round_off(std::string metric, double value, double limit, std::string source);
  void at_least(std::string metric, double value, double limit, std::string source);
  void near(std::string metric, double value, double target, double tolerance, std::string source);
  void report(std::string metric, double value, std::string source);
};

// Where a case may write its report files (CSV, plot data); empty = write nothing.
struct CaseOptions {
  std::string report_dir;
};

struct CaseEntry {
  std::string name;
  std::string description;
  std::function<CaseResult(const CaseOptions&)> run;
  bool in_default_run = true;  // false: run only when named (the refinement study, minutes each)
};

// Every registered case, in report order.
const std::vector<CaseEntry>& all_cases();

// One JSON object on one line: {"case", "passed", "metrics": [{"name","value","limit","passed","source"}]};
// a reported row has "limit": null and "passed": null; "notes" (when there are any) lists the notes;
// a metric with a measured noise band also has "noise_band".
std::string to_json_line(const CaseResult& result);
// The signed distance of a check from its limit, positive while it passes (0 for a reported row).
double margin(const Metric& m);

// Human-readable table: "metric  measured  limit  pass  source" per line.
std::string to_text(const CaseResult& result);
// Writes the metric rows as CSV (name,value,comparison,limit,target,passed,source).
void write_metrics_csv(const CaseResult& result, const std::string& path);

}  // namespace gsph::validation
