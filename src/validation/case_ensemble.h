// A validation case run as a noise ensemble (docs/validation.md#noise-bands): member 0 is the case
// as written, member k > 0 starts moved by perturb_for_ensemble with seed k. It is what a line of
// `gsph validate --json` holds (every member's value, limit and target per metric) and what a
// baseline comparison tests on both sides.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "validation/case_result.h"

namespace gsph::validation {

// The JSON line format of an ensemble; lines without members (format 1, noise bands only) are
// refused by the baseline reader with a message saying how to regenerate them.
inline constexpr int kEnsembleFormat = 2;

struct CaseEnsemble {
  std::string name;
  // 1 + `--ensemble N`. members may hold only 2 of them: when member 1 equalled member 0 bitwise in
  // every row the start's perturbation reaches no row, and every further member would equal it too.
  int requested_members = 1;
  std::vector<CaseResult> members;  // member 0 first

  // At least two members, all bitwise equal to member 0 in every row: the case does not depend
  // on its start at this size of perturbation.
  bool perturbation_reaches_no_row() const;
  // Every metric name of any member: member 0's order, then names only later members have.
  std::vector<std::string> metric_names() const;
  // The metric in each member (nullopt where that member lacks it, e.g. it diverged).
  std::vector<std::optional<Metric>> rows(const std::string& metric) const;
};

// Bitwise the same row: kind, comparison, value, limit and target (NaN equals NaN).
bool same_bits(const Metric& a, const Metric& b);

// A check that passes in some members and fails (or is missing) in others.
struct MemberFailures {
  int failing = 0, members = 0;
};
MemberFailures member_failures(const std::vector<std::optional<Metric>>& rows);

// One JSON object on one line: member 0's fields as to_json_line(CaseResult) writes them, the noise
// band over all members, and per metric "member_values" (and "member_limits", "member_targets"
// for checks), null where a member lacks the row; "format" and "members" at the top.
std::string to_json_line(const CaseEnsemble& ensemble);

}  // namespace gsph::validation
