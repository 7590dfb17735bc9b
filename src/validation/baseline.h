// A solver change judged against a baseline run of the validation cases (`gsph validate
// --baseline`): both sides are noise ensembles; per metric a deterministic or a two-sample
// comparison and a verdict (docs/validation.md#baseline).
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "validation/baseline_file.h"
#include "validation/case_ensemble.h"

namespace gsph::validation {

// The chance that a comparison of a harmless change raises at least one REGRESSION through the
// two-sample tests (Holm's family-wise error rate over its tested rows).
inline constexpr double kFalseAlarmRate = 0.05;
// Rows whose members agree bitwise on both sides: the relative change a harmless change may make
// by round-off (a reordered sum of n terms moves a value by about n ulp; 1e-9 allows 1e7 ulp).
inline constexpr double kRoundOffTolerance = 1e-9;
// A row whose exact value is zero (Metric::round_off) reads round-off; a harmless change draws
// another sample of it, and a last-bit change of an input of up to 1e-14 (45 ulp) scales it by up
// to about that much. It regresses when its largest |value| over the members grows beyond this
// factor (results/gate.md gives the largest growth the harmless changes make).
inline constexpr double kRoundOffGrowth = 100;
// Perturbed members per side a row whose members differ needs (docs/validation.md#baseline).
inline constexpr int kMinTestMembers = 8;

enum class Verdict {
  better,      // a check moved away from its limit, or fails no more
  same,        // no change beyond round-off (deterministic) or not significant (two-sample)
  worse,       // a check that fails in every member moved further from its limit
  regression,  // a check crossed its limit or moved toward it; a check removed or demoted
  flaky,       // a check that passes in some members and fails in others
  changed,     // a reported number moved (no direction is better)
  added,       // not in the baseline (a check that is new and passes)
  removed,     // a reported number that is gone
  dropped,     // a check removed or demoted that the comparison was told to accept
};
const char* verdict_name(Verdict v);

enum class RowTest {
  none,           // decided without a test (added, removed, crossed, flaky, ...)
  deterministic,  // members bitwise equal on each side: relative change against kRoundOffTolerance
  rank_sum,       // members differ: Mann–Whitney on the perturbed members, Holm over the comparison
  round_off,      // a row whose exact value is zero: its largest |value| against kRoundOffGrowth
};

struct CompareOptions {
  std::set<std::string> accepted_drops;  // "case.metric": checks the change removes or demotes
};

struct MetricChange {
  std::string case_name, metric;
  bool is_check = false;                // the baseline's kind (the run's for an added row)
  bool known_failure = false;           // a check that fails in every member on both sides
  double baseline = 0, value = 0;       // member 0 (deterministic) or the tested members' medians
  double baseline_compared = 0, value_compared = 0;  // rank-sum: medians of the tested quantity
  RowTest test = RowTest::none;
  bool relative_margin = false;         // limits differ between runs: margin / |limit| compared
  double relative_change = 0;           // deterministic: |change| / max(|before|, |now|)
  int base_members = 0, now_members = 0;  // members tested on each side
  double p_value = 1, holm_threshold = 0;
  int direction = 0;                    // +1: the compared quantity rose (a check's margin grew)
  Verdict verdict = Verdict::same;
  std::string reason;                   // why, for verdicts decided without a test
};

// Every metric of `now` (any member) and of the baseline's case of the same name (which has at
// least two members). Rank-sum rows carry their p-values and stay `same` until apply_holm judges
// the whole comparison. A `now` of one member (a --fail-fast stop) counts as bitwise constant.
std::vector<MetricChange> compare_case(const CaseEnsemble& now, const Baseline& baseline,
                                       const CompareOptions& options = {});

// The rows of a baseline case that did not run at all (a case removed, or no longer in the default
// run): each check a REGRESSION ("case not run") unless accepted, each reported number removed.
std::vector<MetricChange> judge_case_not_run(const CaseEnsemble& base, const CompareOptions& options = {});

// Holm at kFalseAlarmRate over every rank-sum row of a comparison, then their verdicts.
void apply_holm(std::vector<MetricChange>& changes, double alpha = kFalseAlarmRate);

// A REGRESSION or FLAKY row: the gate fails (exit 1).
bool fails_gate(const MetricChange& change);

// True when this member of `now` already fails the gate whatever the other members give: a check
// that passed in some baseline member fails (or is missing, or is reported) in it.
bool member_fails_gate(const CaseResult& member, const Baseline& baseline,
                       const CompareOptions& options = {});

// A Markdown table: case, metric, baseline, now, change, test, verdict.
std::string to_markdown(const std::vector<MetricChange>& changes);

}  // namespace gsph::validation
