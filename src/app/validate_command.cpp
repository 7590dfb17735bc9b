#include "app/validate_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "validation/baseline.h"
#include "validation/case_ensemble.h"
#include "validation/case_result.h"
#include "validation/ensemble.h"
#include "validation/comparison_statistics.h"
#include "validation/known_failure_pins.h"

namespace gsph::app {

namespace {

std::vector<const validation::CaseEntry*> chosen_cases(const std::vector<std::string>& names) {
  const auto& cases = validation::all_cases();
  std::vector<const validation::CaseEntry*> chosen;
  for (const std::string& name : names) {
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
    for (const auto& c : cases)
      if (c.in_default_run) chosen.push_back(&c);
  return chosen;
}

validation::CaseResult run_case(const validation::CaseEntry& c, const std::string& report_dir) {
  return validation::run_case_guarded(c, {report_dir});
}

struct EnsembleRun {
  validation::CaseEnsemble ensemble;
  bool stopped_by_gate = false;  // --fail-fast: a member failed the gate whatever the others give
};

// Member 0 (the case as written, the one that writes report files), then the perturbed members
// 1..perturbed. After member 1 the run stops when member 1 equals member 0 bitwise in every row
// and `stop_when_unreached`: the perturbation reaches no row, so no further member differs.
EnsembleRun run_ensemble(const validation::CaseEntry& c, int perturbed, const std::string& report_dir,
                         bool stop_when_unreached,
                         const std::function<bool(const validation::CaseResult&)>& fails_gate,
                         unsigned first_member = 0) {
  EnsembleRun run;
  run.ensemble.name = c.name;
  run.ensemble.requested_members = 1 + perturbed;
  for (int k = 0; k <= perturbed; ++k) {
    const validation::ScopedEnsembleMember member(k == 0 ? first_member : static_cast<unsigned>(k));
    run.ensemble.members.push_back(run_case(c, k == 0 ? report_dir : ""));
    if (fails_gate && fails_gate(run.ensemble.members.back())) {
      run.stopped_by_gate = true;
      break;
    }
    if (k == 1 && stop_when_unreached && run.ensemble.perturbation_reaches_no_row()) break;
  }
  return run;
}

// Notes for the checks that pass in some members and fail in others.
std::vector<std::string> flaky_notes(const validation::CaseEnsemble& e) {
  std::vector<std::string> notes;
  for (const std::string& name : e.metric_names()) {
    const auto rows = e.rows(name);
    bool check = false;
    for (const auto& r : rows) check = check || (r && r->is_check());
    if (!check) continue;
    const validation::MemberFailures f = validation::member_failures(rows);
    if (f.failing > 0 && f.failing < f.members)
      notes.push_back("FLAKY: " + name + " fails in " + std::to_string(f.failing) + " of " +
                      std::to_string(f.members) + " members");
  }
  return notes;
}

bool passes_in_every_member(const validation::CaseEnsemble& e) {
  for (const validation::CaseResult& m : e.members)
    if (!m.passed()) return false;
  return true;
}

void check_baseline_case(const std::string& file, const validation::CaseEnsemble& e) {
  const int perturbed = static_cast<int>(e.members.size()) - 1;
  const std::string regenerate = std::string(validation::kRegenerateBaseline) +
                                 " (gsph validate --json --ensemble " +
                                 std::to_string(validation::kMinTestMembers) + ")";
  if (perturbed < 1)
    throw InputError(file, "case " + e.name,
                     "an ensemble (a comparison tests members on both sides): regenerate with " +
                         regenerate,
                     "1 member");
  if (!e.perturbation_reaches_no_row() && perturbed < validation::kMinTestMembers)
    throw InputError(file, "case " + e.name,
                     "at least " + std::to_string(validation::kMinTestMembers) +
                         " perturbed members for rows whose members differ: regenerate with " +
                         regenerate,
                     std::to_string(perturbed));
}

std::string summary(const std::vector<validation::MetricChange>& changes) {
  std::map<validation::Verdict, int> counts;
  int tested = 0, deterministic = 0, round_off = 0, base_members = 0, now_members = 0;
  for (const auto& c : changes) {
    ++counts[c.verdict];
    if (c.test == validation::RowTest::rank_sum) {
      ++tested;
      base_members = std::max(base_members, c.base_members);
      now_members = std::max(now_members, c.now_members);
    }
    if (c.test == validation::RowTest::deterministic) ++deterministic;
    if (c.test == validation::RowTest::round_off) ++round_off;
  }
  std::ostringstream out;
  using validation::Verdict;
  for (Verdict v : {Verdict::regression, Verdict::flaky, Verdict::worse, Verdict::better,
                    Verdict::changed, Verdict::same, Verdict::added, Verdict::removed,
                    Verdict::dropped})
    out << validation::verdict_name(v) << ": " << counts[v] << (v == Verdict::dropped ? "\n" : ", ");
  out << "Rows: " << deterministic << " with bitwise-equal members on both sides (relative "
      << "round-off tolerance " << validation::kRoundOffTolerance << "), " << tested
      << " with members that differ (Mann-Whitney on up to " << base_members << " / " << now_members
      << " perturbed members, Holm over these rows at " << validation::kFalseAlarmRate
      << ": a harmless change gets a REGRESSION from them with a chance of at most "
      << 100 * validation::kFalseAlarmRate << " %), " << round_off
      << " round-off rows (exact value zero: largest |value| within x" << validation::kRoundOffGrowth
      << ").\n";
  if (tested > 0) {
    const double smallest = validation::smallest_rank_sum_p(base_members, now_members);
    if (smallest > validation::kFalseAlarmRate / tested)
      out << "Warning: with " << tested << " tested rows no row can be significant (the smallest p "
          << "of " << base_members << " / " << now_members << " members is " << smallest
          << "): run more members (--ensemble).\n";
  }
  return out.str();
}

}  // namespace

int run_validate(const ValidateOptions& options) {
  const bool comparing = !options.baseline_file.empty();
  if (options.ensemble < -1)
    throw InputError("gsph validate", "--ensemble", "a number of perturbed members >= 0",
                     std::to_string(options.ensemble));
  if (options.member < 0)
    throw InputError("gsph validate", "--member", "a member number >= 0", std::to_string(options.member));
  if (options.member > 0 && (options.ensemble >= 0 || comparing))
    throw InputError("gsph validate", "--member",
                     "not with --ensemble or --baseline (which run members 0..N themselves)", "both given");
  if (comparing && options.json)
    throw InputError("gsph validate", "--json", "not with --baseline (it prints a comparison table)",
                     "both given");
  if (!comparing && (!options.accept_dropped.empty() || options.fail_fast))
    throw InputError("gsph validate", options.fail_fast ? "--fail-fast" : "--accept-dropped",
                     "only with --baseline", "no --baseline");
  if (comparing && options.ensemble >= 0 && options.ensemble < validation::kMinTestMembers)
    throw InputError("gsph validate", "--ensemble",
                     "with --baseline at least " + std::to_string(validation::kMinTestMembers) +
                         " perturbed members (or none given: the baseline's count)",
                     std::to_string(options.ensemble));
  const std::vector<const validation::CaseEntry*> chosen = chosen_cases(options.names);
  if (options.list) {
    for (const validation::CaseEntry* c : chosen) std::cout << c->name << '\n';
    return 0;
  }
  validation::Baseline baseline;
  validation::CompareOptions compare;
  if (comparing) {
    baseline = validation::read_baseline(options.baseline_file);
    for (const validation::CaseEntry* c : chosen) {
      const auto it = baseline.find(c->name);
      if (it != baseline.end()) check_baseline_case(options.baseline_file, it->second);
    }
    for (const std::string& row : options.accept_dropped) {
      const auto dot = row.find('.');
      bool is_check = false;
      if (dot != std::string::npos && baseline.count(row.substr(0, dot)) > 0)
        for (const auto& r : baseline.at(row.substr(0, dot)).rows(row.substr(dot + 1)))
          is_check = is_check || (r && r->is_check());
      if (!is_check)
        throw InputError("gsph validate", "--accept-dropped", "CASE.METRIC of a check in the baseline",
                         row);
      compare.accepted_drops.insert(row);
    }
  }
  if (!options.report_dir.empty()) std::filesystem::create_directories(options.report_dir);
  bool all_passed = true;
  std::vector<validation::MetricChange> changes;
  std::string stopped;
  int index = 0;
  for (const validation::CaseEntry* c : chosen) {
    const auto start = std::chrono::steady_clock::now();
    const auto base = baseline.find(c->name);
    const bool in_baseline = base != baseline.end();
    int perturbed = std::max(options.ensemble, 0);
    bool stop_when_unreached = true;
    if (comparing) {
      if (options.ensemble < 0)
        perturbed = in_baseline ? base->second.requested_members - 1 : validation::kMinTestMembers;
      perturbed = std::max(perturbed, 1);
      stop_when_unreached = !in_baseline || base->second.perturbation_reaches_no_row();
    }
    std::function<bool(const validation::CaseResult&)> gate;
    if (options.fail_fast)
      gate = [&](const validation::CaseResult& m) {
        return validation::member_fails_gate(m, baseline, compare);
      };
    EnsembleRun run = run_ensemble(*c, perturbed, options.report_dir, stop_when_unreached, gate,
                                   static_cast<unsigned>(options.member));
    validation::CaseEnsemble& e = run.ensemble;
    for (const std::string& note : flaky_notes(e)) e.members[0].notes.push_back(note);
    const bool passed = passes_in_every_member(e);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "validate [" << ++index << '/' << chosen.size() << "] " << c->name << ": "
              << (passed ? "passed" : "FAILED") << ", " << e.members.size() << " member"
              << (e.members.size() == 1 ? "" : "s") << ", " << std::lround(seconds) << " s"
              << std::endl;
    all_passed = all_passed && passed;
    if (comparing) {
      const auto rows = validation::compare_case(e, baseline, compare);
      changes.insert(changes.end(), rows.begin(), rows.end());
      if (run.stopped_by_gate) {
        stopped = c->name + " member " + std::to_string(e.members.size() - 1);
        break;
      }
    } else if (options.json) {
      std::cout << validation::to_json_line(e) << std::endl;
    } else {
      std::cout << validation::to_text(e.members[0]) << std::endl;
    }
  }
  if (!comparing) return all_passed ? 0 : 1;
  // With no names the run is the default run: a baseline case outside it did not run at all.
  if (options.names.empty() && stopped.empty())
    for (const auto& [name, base] : baseline) {
      bool ran = false;
      for (const validation::CaseEntry* c : chosen) ran = ran || c->name == name;
      if (ran) continue;
      const auto rows = validation::judge_case_not_run(base, compare);
      changes.insert(changes.end(), rows.begin(), rows.end());
    }
  validation::apply_holm(changes);
  std::cout << "Compared with " << options.baseline_file << " (docs/validation.md#baseline)\n\n"
            << validation::to_markdown(changes) << '\n'
            << summary(changes);
  if (!stopped.empty())
    std::cout << "Stopped at " << stopped << " (--fail-fast): a check fails the gate there whatever "
              << "the other members give; the later members and cases did not run.\n";
  for (const auto& c : changes)
    if (validation::fails_gate(c)) return 1;
  return 0;
}

}  // namespace gsph::app
