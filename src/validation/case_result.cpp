#include "validation/case_result.h"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"

namespace gsph::validation {

bool Metric::passed() const {
  if (report_only) return false;
  switch (comparison) {
    case Comparison::at_most: return value <= limit;
    case Comparison::at_least: return value >= limit;
    case Comparison::near: return std::abs(value - target) <= limit;
  }
  return false;
}

double margin(const Metric& m) {
  if (m.report_only) return 0;
  switch (m.comparison) {
    case Comparison::at_most: return m.limit - m.value;
    case Comparison::at_least: return m.value - m.limit;
    case Comparison::near: return m.limit - std::abs(m.value - m.target);
  }
  return 0;
}

bool CaseResult::passed() const {
  bool any_check = false;
  for (const Metric& m : metrics) {
    if (!m.is_check()) continue;
    if (!m.passed()) return false;
    any_check = true;
  }
  return any_check;
}

void CaseResult::at_most(std::string metric, double value, double limit, std::string source) {
  metrics.push_back({std::move(metric), value, limit, 0, Comparison::at_most, std::move(source)});
}
void CaseResult::at_most_round_off(std::string metric, double value, double limit, std::string source) {
  at_most(std::move(metric), value, limit, std::move(source));
  metrics.back().round_off = true;
}
void CaseResult::at_least(std::string metric, double value, double limit, std::string source) {
  metrics.push_back({std::move(metric), value, limit, 0, Comparison::at_least, std::move(source)});
}
void CaseResult::near(std::string metric, double value, double target, double tolerance,
                      std::string source) {
  metrics.push_back(
      {std::move(metric), value, tolerance, target, Comparison::near, std::move(source)});
}
void CaseResult::report(std::string metric, double value, std::string source) {
  metrics.push_back({std::move(metric), value, 0, 0, Comparison::at_most, std::move(source), true});
}

namespace {
const char* comparison_name(const Metric& m) {
  if (m.report_only) return "report";
  switch (m.comparison) {
    case Comparison::at_most: return "<=";
    case Comparison::at_least: return ">=";
    case Comparison::near: return "near";
  }
  return "?";
}
// JSON has no NaN/inf: write them as strings so the line stays valid JSON.
nlohmann::json number_or_string(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}
}  // namespace

std::string to_json_line(const CaseResult& result) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const Metric& m : result.metrics) {
    nlohmann::json row = {{"name", m.name},
                          {"value", number_or_string(m.value)},
                          {"comparison", comparison_name(m)},
                          {"limit", m.report_only ? nlohmann::json(nullptr) : number_or_string(m.limit)},
                          {"passed", m.is_check() ? nlohmann::json(m.passed())
                                                  : nlohmann::json(nullptr)},
                          {"source", m.source}};
    if (m.comparison == Comparison::near && !m.report_only) row["target"] = m.target;
    if (m.noise_band >= 0) row["noise_band"] = m.noise_band;
    if (m.round_off) row["round_off"] = true;
    metrics.push_back(row);
  }
  nlohmann::json line{{"case", result.name}, {"passed", result.passed()}, {"metrics", metrics}};
  if (!result.notes.empty()) line["notes"] = result.notes;
  return line.dump();
}

std::string to_text(const CaseResult& result) {
  std::ostringstream out;
  out << "case " << result.name << ": " << (result.passed() ? "PASSED" : "FAILED") << '\n';
  for (const Metric& m : result.metrics) {
    out << "  " << std::left << std::setw(44) << m.name << ' ' << std::setw(14)
        << std::setprecision(7) << m.value << ' ';
    if (m.report_only) {
      out << std::setw(26) << "(reported)";
    } else {
      std::ostringstream limit;
      limit << comparison_name(m) << ' ';
      if (m.comparison == Comparison::near) limit << m.target << " +- ";
      limit << std::setprecision(4) << m.limit;
      out << std::setw(26) << limit.str();
    }
    const char* verdict = m.is_check() ? (m.passed() ? "pass" : "FAIL") : "—   ";
    out << ' ' << verdict << "  " << m.source << '\n';
  }
  for (const std::string& note : result.notes) out << "  note: " << note << '\n';
  return out.str();
}

namespace {
// Ten significant digits, as the value column: std::to_string's fixed six decimals printed a
// limit of 1e-12 as 0.000000.
std::string csv_number(double x) {
  std::ostringstream out;
  out << std::setprecision(10) << x;
  return out.str();
}
}  // namespace

void write_metrics_csv(const CaseResult& result, const std::string& path) {
  std::ostringstream out;
  out << "case,metric,value,comparison,limit,target,passed,source\n";
  out << std::setprecision(10);
  for (const Metric& m : result.metrics) {
    std::string source = m.source;
    for (char& c : source)
      if (c == '"') c = '\'';
    out << result.name << ',' << m.name << ',' << m.value << ',' << comparison_name(m) << ','
        << (m.report_only ? std::string() : csv_number(m.limit)) << ','
        << (m.comparison == Comparison::near ? csv_number(m.target) : std::string()) << ','
        << (m.is_check() ? (m.passed() ? "true" : "false") : "") << ",\"" << source << "\"\n";
  }
  io::write_file_atomically(path, out.str());
}

}  // namespace gsph::validation
