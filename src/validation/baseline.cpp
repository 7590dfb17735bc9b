#include "validation/baseline.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"

namespace gsph::validation {

namespace {

double number_of(const nlohmann::json& x) {
  if (x.is_number()) return x.get<double>();
  if (x.is_string()) {  // to_json_line writes non-finite values as strings
    const std::string s = x.get<std::string>();
    if (s == "inf") return HUGE_VAL;
    if (s == "-inf") return -HUGE_VAL;
    return std::nan("");
  }
  throw std::runtime_error("not a number");
}

Metric metric_of(const nlohmann::json& row) {
  Metric m;
  m.name = row.at("name").get<std::string>();
  m.value = number_of(row.at("value"));
  const std::string comparison = row.at("comparison").get<std::string>();
  m.report_only = comparison == "report";
  if (!m.report_only) {
    m.limit = number_of(row.at("limit"));
    if (comparison == "<=") m.comparison = Comparison::at_most;
    else if (comparison == ">=") m.comparison = Comparison::at_least;
    else if (comparison == "near") {
      m.comparison = Comparison::near;
      m.target = number_of(row.at("target"));
    } else {
      throw std::runtime_error("unknown comparison " + comparison);
    }
  }
  if (row.contains("noise_band")) m.noise_band = number_of(row.at("noise_band"));
  if (row.contains("source")) m.source = row.at("source").get<std::string>();
  return m;
}

std::string format(double x) {
  std::ostringstream out;
  out << std::setprecision(6) << x;
  return out.str();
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
      const nlohmann::json j = nlohmann::json::parse(line);
      auto& metrics = baseline[j.at("case").get<std::string>()];
      for (const nlohmann::json& row : j.at("metrics")) {
        Metric m = metric_of(row);
        metrics[m.name] = m;
      }
    } catch (const std::exception& e) {
      throw InputError("gsph validate --baseline", path + " line " + std::to_string(number),
                       "a line of `gsph validate --json`", e.what());
    }
  }
  if (baseline.empty())
    throw InputError("gsph validate --baseline", path, "a line of `gsph validate --json`",
                     "no case in the file");
  return baseline;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::better: return "better";
    case Verdict::same: return "same";
    case Verdict::worse: return "worse";
    case Verdict::regression: return "REGRESSION";
    case Verdict::changed: return "changed";
    case Verdict::added: return "added";
    case Verdict::removed: return "removed";
  }
  return "?";
}

double noise_band_of(const Metric& baseline, double measured_band) {
  const double floor = 1e-9 * std::abs(baseline.value) +
                       (baseline.report_only ? 0.0 : 1e-2 * std::abs(baseline.limit));
  return std::isfinite(measured_band) && measured_band > floor ? measured_band : floor;
}

namespace {

Verdict judge(const Metric& before, const Metric& now, double band) {
  if (!now.is_check()) {
    if (std::isnan(now.value) != std::isnan(before.value)) return Verdict::changed;
    return std::abs(now.value - before.value) > band ? Verdict::changed : Verdict::same;
  }
  if (before.passed() && !now.passed()) return Verdict::regression;
  if (!before.passed() && now.passed()) return Verdict::better;
  const double change = margin(now) - margin(before);
  if (change < -band) return now.passed() ? Verdict::regression : Verdict::worse;
  if (change > band) return Verdict::better;
  return Verdict::same;
}

}  // namespace

std::vector<MetricChange> compare_with_baseline(const CaseResult& now, const Baseline& baseline,
                                                const Baseline& noise) {
  std::vector<MetricChange> changes;
  const auto base_case = baseline.find(now.name);
  const auto noise_case = noise.find(now.name);
  for (const Metric& m : now.metrics) {
    MetricChange c{now.name, m.name, m.is_check(), std::nan(""), m.value};
    const Metric* before = nullptr;
    if (base_case != baseline.end()) {
      const auto it = base_case->second.find(m.name);
      if (it != base_case->second.end()) before = &it->second;
    }
    if (before == nullptr || before->report_only != m.report_only) {
      // A new check that fails (e.g. a case that now diverges) is judged, not just listed.
      c.verdict = m.is_check() && !m.passed() ? Verdict::regression : Verdict::added;
      changes.push_back(c);
      continue;
    }
    double measured = -1;
    if (noise_case != noise.end()) {
      const auto it = noise_case->second.find(m.name);
      if (it != noise_case->second.end()) measured = it->second.noise_band;
    }
    c.baseline = before->value;
    c.noise_measured = measured >= 0;
    c.noise_band = noise_band_of(*before, measured);
    c.verdict = judge(*before, m, c.noise_band);
    changes.push_back(c);
  }
  if (base_case != baseline.end())
    for (const auto& [name, before] : base_case->second) {
      bool present = false;
      for (const Metric& m : now.metrics) present = present || m.name == name;
      if (present) continue;
      MetricChange c{now.name, name, before.is_check(), before.value, std::nan("")};
      c.verdict = Verdict::removed;
      changes.push_back(c);
    }
  return changes;
}

std::string to_markdown(const std::vector<MetricChange>& changes) {
  std::ostringstream out;
  out << "| case | metric | baseline | now | change | noise band | verdict |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const MetricChange& c : changes) {
    const bool both = !std::isnan(c.baseline) && !std::isnan(c.value);
    out << "| " << c.case_name << " | " << c.metric << (c.is_check ? "" : " (reported)") << " | "
        << (std::isnan(c.baseline) ? "—" : format(c.baseline)) << " | "
        << (c.verdict == Verdict::removed ? "—" : format(c.value)) << " | "
        << (both ? format(c.value - c.baseline) : "—") << " | "
        << (both ? (c.noise_measured ? "" : "floor ") + format(c.noise_band) : "—") << " | "
        << (c.verdict == Verdict::regression ? "**REGRESSION**" : verdict_name(c.verdict))
        << " |\n";
  }
  return out.str();
}

}  // namespace gsph::validation
