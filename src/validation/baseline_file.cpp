#include "validation/baseline_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/errors.h"

namespace gsph::validation {

namespace {

double number_of(const nlohmann::json& x) {
  if (x.is_number()) return x.get<double>();
  if (x.is_string()) {  // to_json_line writes non-finite values as strings
    const std::string s = x.get<std::string>();
    if (s == "inf") return HUGE_VAL;
    if (s == "-inf") return -HUGE_VAL;
    if (s == "nan") return std::nan("");
  }
  throw std::runtime_error("not a number: " + x.dump());
}

// The fields every member shares: name, kind, comparison, source.
Metric shared_fields(const nlohmann::json& row) {
  Metric m;
  m.name = row.at("name").get<std::string>();
  const std::string comparison = row.at("comparison").get<std::string>();
  m.report_only = comparison == "report";
  if (comparison == "<=") m.comparison = Comparison::at_most;
  else if (comparison == ">=") m.comparison = Comparison::at_least;
  else if (comparison == "near") m.comparison = Comparison::near;
  else if (!m.report_only) throw std::runtime_error("unknown comparison " + comparison);
  if (row.contains("source")) m.source = row.at("source").get<std::string>();
  m.round_off = row.value("round_off", false);
  return m;
}

const nlohmann::json& member_array(const nlohmann::json& row, const char* key, std::size_t n) {
  const nlohmann::json& a = row.at(key);
  if (!a.is_array() || a.size() != n)
    throw std::runtime_error(std::string(key) + " of " + row.at("name").dump() + ": expected " +
                             std::to_string(n) + " members, found " + a.dump());
  return a;
}

CaseEnsemble ensemble_of(const nlohmann::json& line) {
  if (!line.contains("format"))
    throw std::runtime_error(
        "a line of the older format without members (one value and a noise band per metric); "
        "a comparison tests every member: regenerate the file with " +
        std::string(kRegenerateBaseline) + " (gsph validate --json --ensemble 8)");
  const int format = line.at("format").get<int>();
  if (format != kEnsembleFormat)
    throw std::runtime_error("format " + std::to_string(format) + ", this gsph reads format " +
                             std::to_string(kEnsembleFormat));
  CaseEnsemble e;
  e.name = line.at("case").get<std::string>();
  const std::size_t n = line.at("members").get<std::size_t>();
  e.requested_members = line.at("requested_members").get<int>();
  if (n < 1 || static_cast<int>(n) > e.requested_members)
    throw std::runtime_error("members " + std::to_string(n) + " of requested " +
                             std::to_string(e.requested_members));
  e.members.assign(n, CaseResult{});
  for (CaseResult& member : e.members) member.name = e.name;
  for (const nlohmann::json& row : line.at("metrics")) {
    const Metric shared = shared_fields(row);
    const nlohmann::json& values = member_array(row, "member_values", n);
    for (std::size_t k = 0; k < n; ++k) {
      if (values[k].is_null()) continue;  // this member lacks the row
      Metric m = shared;
      m.value = number_of(values[k]);
      if (m.is_check()) m.limit = number_of(member_array(row, "member_limits", n)[k]);
      if (m.is_check() && m.comparison == Comparison::near)
        m.target = number_of(member_array(row, "member_targets", n)[k]);
      e.members[k].metrics.push_back(m);
    }
  }
  return e;
}

}  // namespace

Baseline read_baseline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("gsph validate --baseline", path, "a readable file", "cannot open it");
  Baseline baseline;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      CaseEnsemble e = ensemble_of(nlohmann::json::parse(line));
      const std::string name = e.name;
      if (!baseline.emplace(name, std::move(e)).second)
        throw std::runtime_error("case " + name + " a second time");
    } catch (const std::exception& e) {
      throw InputError("gsph validate --baseline", path + " line " + std::to_string(number),
                       "a line of `gsph validate --json` (format " +
                           std::to_string(kEnsembleFormat) + ")",
                       e.what());
    }
  }
  if (baseline.empty())
    throw InputError("gsph validate --baseline", path, "a line of `gsph validate --json`",
                     "no case in the file");
  return baseline;
}

std::vector<std::string> coverage_gaps(const CaseResult& run, const Baseline& baseline) {
  const auto found = baseline.find(run.name);
  if (found == baseline.end()) return {"case " + run.name + ": not in the baseline"};
  std::vector<std::string> gaps;
  const CaseEnsemble& base = found->second;
  for (const Metric& m : run.metrics) {
    bool present = false, check = false;
    for (const auto& r : base.rows(m.name))
      if (r) present = true, check = r->is_check();
    if (!present)
      gaps.push_back(run.name + "." + m.name + ": not in the baseline");
    else if (check != m.is_check())
      gaps.push_back(run.name + "." + m.name + ": a " + (m.is_check() ? "check" : "reported number") +
                     ", in the baseline a " + (check ? "check" : "reported number"));
  }
  for (const std::string& name : base.metric_names()) {
    bool present = false;
    for (const Metric& m : run.metrics) present = present || m.name == name;
    if (!present) gaps.push_back(run.name + "." + name + ": in the baseline, not in this run");
  }
  return gaps;
}

}  // namespace gsph::validation
