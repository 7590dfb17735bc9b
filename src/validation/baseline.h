// A solver change judged against a baseline run of the validation cases (`gsph validate
// --baseline`): per metric the change, its noise band and a verdict (docs/validation.md#baseline).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "validation/case_result.h"

namespace gsph::validation {

// The metrics of a `gsph validate --json` output, by case and metric name.
using Baseline = std::map<std::string, std::map<std::string, Metric>>;

// Reads a JSON-lines file written by `gsph validate --json`; InputError names the bad line.
Baseline read_baseline(const std::string& path);

enum class Verdict {
  better,      // a check moved away from its limit by more than its noise band
  same,        // moved by no more than its noise band
  worse,       // a failing check moved further from its limit by more than its noise band
  regression,  // a check crossed its limit, or moved toward it by more than its noise band
  changed,     // a reported number moved by more than its noise band (no direction is better)
  added,       // not in the baseline
  removed,     // in the baseline, not in this run
};
const char* verdict_name(Verdict v);

struct MetricChange {
  std::string case_name, metric;
  bool is_check = false;
  double baseline = 0, value = 0;
  double noise_band = 0;
  bool noise_measured = false;  // false: the round-off floor alone (no ensemble spread known)
  Verdict verdict = Verdict::same;
};

// The band a change must exceed: the measured ensemble spread when there is one, never less than
// the round-off floor 1e-9 |value| + 1e-2 |limit| (docs/validation.md#noise-bands).
double noise_band_of(const Metric& baseline, double measured_band);

// Every metric of `now` against the baseline's case of the same name; the noise bands come from
// `noise` (a baseline with measured bands; it may be `baseline` itself).
std::vector<MetricChange> compare_with_baseline(const CaseResult& now, const Baseline& baseline,
                                                const Baseline& noise);

// A Markdown table: case, metric, baseline, value, change, noise band, verdict.
std::string to_markdown(const std::vector<MetricChange>& changes);

}  // namespace gsph::validation
