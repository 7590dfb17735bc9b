#include "validation/baseline.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.h"
#include "validation/comparison_statistics.h"

namespace gsph::validation {

namespace {

using Rows = std::vector<std::optional<Metric>>;

const Metric* first_present(const Rows& rows) {
  for (const auto& r : rows)
    if (r) return &*r;
  return nullptr;
}

// A check in any member (a row reported in member 0 may be a check in another).
bool any_check(const Rows& rows) {
  for (const auto& r : rows)
    if (r && r->is_check()) return true;
  return false;
}

bool constant(const Rows& rows) {
  for (const auto& r : rows)
    if (!r || !rows[0] || !same_bits(*r, *rows[0])) return false;
  return !rows.empty();
}

// The limit (and target) of every member on both sides is the same number.
bool limits_fixed(const Rows& a, const Rows& b) {
  const Metric* ref = first_present(a);
  for (const Rows* side : {&a, &b})
    for (const auto& r : *side)
      if (r && r->is_check() &&
          (r->limit != ref->limit ||
           (r->comparison == Comparison::near && r->target != ref->target)))
        return false;
  return true;
}

// What is compared: a reported number's value, a check's margin (positive while it passes), or
// the margin in units of its own limit when the limit is recomputed in every run.
double compared_quantity(const Metric& m, bool relative) {
  if (m.report_only) return m.value;
  const double g = margin(m);
  return relative && m.limit != 0 ? g / std::abs(m.limit) : g;
}

double median(std::vector<double> x) {
  x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return std::isnan(v); }), x.end());
  if (x.empty()) return std::nan("");
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// The perturbed members' rows (member 0 is the case as written, not a random start). A side that
// stopped at two members because its start's perturbation reaches no row stands for `fill` equal
// members.
Rows tested_rows(const CaseEnsemble& side, const Rows& rows, std::size_t fill) {
  Rows tested(rows.begin() + 1, rows.end());
  if (side.perturbation_reaches_no_row() &&
      static_cast<int>(side.members.size()) < side.requested_members)
    tested.resize(std::max(tested.size(), fill), rows[1]);
  return tested;
}

double relative_change(double before, double now) {
  if (std::isnan(before) != std::isnan(now)) return HUGE_VAL;
  if (before == now || (std::isnan(before) && std::isnan(now))) return 0;
  return std::abs(now - before) / std::max(std::abs(before), std::abs(now));
}

double largest_magnitude(const Rows& rows) {
  double largest = 0;
  for (const auto& r : rows)
    if (r) largest = std::max(largest, std::abs(r->value));
  return largest;
}

std::string members_text(const MemberFailures& f) {
  return std::to_string(f.failing) + " of " + std::to_string(f.members) + " members";
}

std::string format(double x) {
  std::ostringstream out;
  out << std::setprecision(6) << x;
  return out.str();
}

std::string short_format(double x) {
  std::ostringstream out;
  out << std::setprecision(2) << x;
  return out.str();
}

// A row of the baseline that this run lacks (or demoted): a check is a REGRESSION unless the
// comparison accepts the drop, a reported number is removed.
void judge_gone(MetricChange& c, bool accepted, const std::string& why) {
  if (!c.is_check) {
    c.verdict = Verdict::removed;
    c.reason = why;
    return;
  }
  c.verdict = accepted ? Verdict::dropped : Verdict::regression;
  c.reason = why + (accepted ? " (accepted by --accept-dropped)" : "");
}

// A row of `now` that the baseline does not have (or had as a reported number).
MetricChange judge_added(MetricChange c, const Rows& now_rows, bool was_reported) {
  c.is_check = any_check(now_rows);
  c.verdict = Verdict::added;
  c.reason = was_reported ? "was a reported number" : "not in the baseline";
  if (!c.is_check) return c;
  const MemberFailures f = member_failures(now_rows);
  if (f.failing == f.members) {
    c.verdict = Verdict::regression;
    c.reason = "a new check that fails in every member";
  } else if (f.failing > 0) {
    c.verdict = Verdict::flaky;
    c.reason = "a new check that fails in " + members_text(f);
  }
  return c;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::better: return "better";
    case Verdict::same: return "same";
    case Verdict::worse: return "worse";
    case Verdict::regression: return "REGRESSION";
    case Verdict::flaky: return "FLAKY";
    case Verdict::changed: return "changed";
    case Verdict::added: return "added";
    case Verdict::removed: return "removed";
    case Verdict::dropped: return "dropped";
  }
  return "?";
}

bool fails_gate(const MetricChange& change) {
  return change.verdict == Verdict::regression || change.verdict == Verdict::flaky;
}

std::vector<MetricChange> compare_case(const CaseEnsemble& now, const Baseline& baseline,
                                       const CompareOptions& options) {
  const auto found = baseline.find(now.name);
  const CaseEnsemble* base = found == baseline.end() ? nullptr : &found->second;
  if (base != nullptr) GSPH_CHECK(base->members.size() >= 2, "the reader keeps two members");
  std::vector<std::string> names = now.metric_names();
  if (base != nullptr)
    for (const std::string& n : base->metric_names())
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  std::vector<MetricChange> changes;
  for (const std::string& name : names) {
    const Rows now_rows = now.rows(name);
    const Rows base_rows = base != nullptr ? base->rows(name) : Rows{};
    const Metric* now_any = first_present(now_rows);
    const Metric* base_any = first_present(base_rows);
    MetricChange c;
    c.case_name = now.name;
    c.metric = name;
    c.base_members = static_cast<int>(base_rows.size());
    c.now_members = static_cast<int>(now_rows.size());
    c.baseline = !base_rows.empty() && base_rows[0] ? base_rows[0]->value : std::nan("");
    c.value = now_rows[0] ? now_rows[0]->value : std::nan("");
    if (base_any == nullptr || (!any_check(base_rows) && now_any != nullptr && any_check(now_rows))) {
      changes.push_back(judge_added(c, now_rows, base_any != nullptr));
      continue;
    }
    c.is_check = any_check(base_rows);
    const bool accepted = options.accepted_drops.count(now.name + "." + name) > 0;
    if (now_any == nullptr || (c.is_check && !any_check(now_rows))) {
      judge_gone(c, accepted,
                 !c.is_check ? "not in this run"
                             : (now_any == nullptr ? "check removed" : "check demoted to reported"));
      changes.push_back(c);
      continue;
    }
    MemberFailures now_failures, base_failures;
    if (c.is_check) {
      now_failures = member_failures(now_rows);
      base_failures = member_failures(base_rows);
      if (now_failures.failing > 0 && now_failures.failing < now_failures.members) {
        c.verdict = Verdict::flaky;
        c.reason = "fails in " + members_text(now_failures);
        changes.push_back(c);
        continue;
      }
      if (now_failures.failing == now_failures.members &&
          base_failures.failing < base_failures.members) {
        c.verdict = Verdict::regression;
        c.reason = "fails in every member (failed in " + members_text(base_failures) + ")";
        changes.push_back(c);
        continue;
      }
      if (now_failures.failing == 0 && base_failures.failing == base_failures.members) {
        c.verdict = Verdict::better;
        c.reason = "passes in every member (failed in every one)";
        changes.push_back(c);
        continue;
      }
    }
    c.known_failure = c.is_check && now_failures.failing == now_failures.members;
    c.relative_margin = c.is_check && !limits_fixed(base_rows, now_rows);
    if (base_any->round_off || now_any->round_off) {
      const double before = largest_magnitude(base_rows), after = largest_magnitude(now_rows);
      c.test = RowTest::round_off;
      c.baseline = before;
      c.value = after;
      c.relative_change = before > 0 ? after / before : 0;
      if (before > 0 && after > kRoundOffGrowth * before) {
        c.direction = -1;
        c.verdict = c.known_failure ? Verdict::worse : Verdict::regression;
      } else if (after * kRoundOffGrowth < before) {
        c.direction = 1;
        c.verdict = Verdict::better;
      }
      changes.push_back(c);
      continue;
    }
    if (constant(base_rows) && constant(now_rows)) {
      const Metric &before = *base_rows[0], &after = *now_rows[0];
      c.test = RowTest::deterministic;
      c.relative_change = c.relative_margin
                              ? relative_change(compared_quantity(before, true),
                                                compared_quantity(after, true))
                              : relative_change(before.value, after.value);
      if (c.relative_change > kRoundOffTolerance) {
        const double rise =
            compared_quantity(after, c.relative_margin) - compared_quantity(before, c.relative_margin);
        c.direction = rise > 0 ? 1 : (rise < 0 ? -1 : 0);
        if (!c.is_check) c.verdict = Verdict::changed;
        else if (c.direction > 0) c.verdict = Verdict::better;
        else if (c.direction < 0) c.verdict = c.known_failure ? Verdict::worse : Verdict::regression;
        else c.verdict = Verdict::changed;  // NaN on one side only (a reported row)
      }
      changes.push_back(c);
      continue;
    }
    const Rows base_tested = tested_rows(*base, base_rows, now_rows.size() - 1);
    const Rows now_tested = tested_rows(now, now_rows, base_rows.size() - 1);
    std::vector<double> a, b, base_values, now_values;
    int base_nan = 0, now_nan = 0;
    for (const auto& r : base_tested)
      if (r) {
        a.push_back(compared_quantity(*r, c.relative_margin));
        base_values.push_back(r->value);
        base_nan += std::isnan(a.back());
      }
    for (const auto& r : now_tested)
      if (r) {
        b.push_back(compared_quantity(*r, c.relative_margin));
        now_values.push_back(r->value);
        now_nan += std::isnan(b.back());
      }
    c.test = RowTest::rank_sum;
    c.base_members = static_cast<int>(a.size());
    c.now_members = static_cast<int>(b.size());
    c.baseline = median(base_values);
    c.value = median(now_values);
    c.baseline_compared = median(a);
    c.value_compared = median(b);
    if (base_nan * static_cast<long>(b.size()) != now_nan * static_cast<long>(a.size())) {
      c.test = RowTest::none;
      c.verdict = Verdict::changed;  // only reported rows reach here with NaNs (a NaN check fails)
      c.reason = "NaN in " + std::to_string(now_nan) + " of " + std::to_string(b.size()) +
                 " members (was " + std::to_string(base_nan) + " of " + std::to_string(a.size()) + ")";
      changes.push_back(c);
      continue;
    }
    const RankSumResult r = rank_sum_test(a, b);
    c.p_value = r.p_value;
    c.direction = r.direction;
    changes.push_back(c);
  }
  return changes;
}

std::vector<MetricChange> judge_case_not_run(const CaseEnsemble& base, const CompareOptions& options) {
  std::vector<MetricChange> changes;
  for (const std::string& name : base.metric_names()) {
    const Rows rows = base.rows(name);
    MetricChange c;
    c.case_name = base.name;
    c.metric = name;
    c.is_check = any_check(rows);
    c.base_members = static_cast<int>(rows.size());
    c.baseline = rows[0] ? rows[0]->value : std::nan("");
    c.value = std::nan("");
    judge_gone(c, options.accepted_drops.count(base.name + "." + name) > 0, "case not run");
    changes.push_back(c);
  }
  return changes;
}

void apply_holm(std::vector<MetricChange>& changes, double alpha) {
  std::vector<std::size_t> tested;
  std::vector<double> p;
  for (std::size_t i = 0; i < changes.size(); ++i)
    if (changes[i].test == RowTest::rank_sum) tested.push_back(i), p.push_back(changes[i].p_value);
  const std::vector<bool> rejected = holm_rejections(p, alpha);
  std::vector<double> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < tested.size(); ++k) {
    MetricChange& c = changes[tested[k]];
    const std::size_t rank = std::lower_bound(sorted.begin(), sorted.end(), c.p_value) - sorted.begin();
    c.holm_threshold = alpha / static_cast<double>(p.size() - rank);
    c.verdict = Verdict::same;
    if (!rejected[k]) continue;
    // Significant but within round-off of the value: a systematic shift a last-bit change makes
    // (the start perturbation spreads some rows less than that).
    // (For a limit recomputed per run the tested quantity is margin / |limit|: its medians.)
    const bool within_round_off =
        c.relative_margin ? relative_change(c.baseline_compared, c.value_compared) <= kRoundOffTolerance
                          : relative_change(c.baseline, c.value) <= kRoundOffTolerance;
    if (within_round_off) continue;
    if (!c.is_check || c.direction == 0) c.verdict = Verdict::changed;
    else if (c.direction > 0) c.verdict = Verdict::better;
    else c.verdict = c.known_failure ? Verdict::worse : Verdict::regression;
  }
}

bool member_fails_gate(const CaseResult& member, const Baseline& baseline,
                       const CompareOptions& options) {
  const auto found = baseline.find(member.name);
  auto failed_in_every_baseline_member = [&](const std::string& name) {
    if (found == baseline.end()) return false;
    const Rows rows = found->second.rows(name);
    if (!any_check(rows)) return false;
    const MemberFailures f = member_failures(rows);
    return f.failing == f.members;
  };
  for (const Metric& m : member.metrics)
    if (m.is_check() && !m.passed() && !failed_in_every_baseline_member(m.name)) return true;
  if (found == baseline.end()) return false;
  for (const std::string& name : found->second.metric_names()) {
    if (!any_check(found->second.rows(name)) || failed_in_every_baseline_member(name) ||
        options.accepted_drops.count(member.name + "." + name) > 0)
      continue;
    const auto it = std::find_if(member.metrics.begin(), member.metrics.end(),
                                 [&](const Metric& m) { return m.name == name; });
    if (it == member.metrics.end() || it->report_only) return true;  // removed or demoted
  }
  return false;
}

std::string to_markdown(const std::vector<MetricChange>& changes) {
  std::ostringstream out;
  out << "| case | metric | baseline | now | change | test | verdict |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const MetricChange& c : changes) {
    const bool both = !std::isnan(c.baseline) && !std::isnan(c.value);
    std::string test;
    switch (c.test) {
      case RowTest::deterministic:
        test = "bitwise-equal members, relative change " + short_format(c.relative_change) +
               (c.relative_margin ? " of margin / limit" : "");
        break;
      case RowTest::rank_sum:
        test = "medians of " + std::to_string(c.base_members) + " / " +
               std::to_string(c.now_members) + (c.relative_margin ? " (margin / limit tested)" : "") +
               ", p " + short_format(c.p_value) + ", Holm " + short_format(c.holm_threshold);
        break;
      case RowTest::round_off:
        test = "round-off row: largest |value| " +
               (c.baseline > 0 ? "x" + short_format(c.relative_change) : std::string("from 0 (no scale)")) +
               " (limit x" + short_format(kRoundOffGrowth) + ")";
        break;
      case RowTest::none: test = c.reason; break;
    }
    const bool loud = fails_gate(c);
    out << "| " << c.case_name << " | " << c.metric << (c.is_check ? "" : " (reported)") << " | "
        << (std::isnan(c.baseline) && c.verdict == Verdict::added ? "—" : format(c.baseline))
        << " | " << (std::isnan(c.value) && c.verdict != Verdict::same ? "—" : format(c.value))
        << " | " << (both ? format(c.value - c.baseline) : "—") << " | " << test << " | "
        << (loud ? "**" : "") << verdict_name(c.verdict) << (loud ? "**" : "") << " |\n";
  }
  return out.str();
}

}  // namespace gsph::validation
