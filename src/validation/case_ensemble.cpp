#include "validation/case_ensemble.h"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "validation/ensemble.h"

namespace gsph::validation {

namespace {

bool same_double(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

nlohmann::json number_or_string(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

const Metric* find(const CaseResult& r, const std::string& name) {
  for (const Metric& m : r.metrics)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace

bool same_bits(const Metric& a, const Metric& b) {
  if (a.report_only != b.report_only || !same_double(a.value, b.value)) return false;
  if (a.report_only) return true;
  return a.comparison == b.comparison && same_double(a.limit, b.limit) &&
         (a.comparison != Comparison::near || same_double(a.target, b.target));
}

bool CaseEnsemble::perturbation_reaches_no_row() const {
  if (members.size() < 2) return false;
  for (std::size_t k = 1; k < members.size(); ++k) {
    if (members[k].metrics.size() != members[0].metrics.size()) return false;
    for (std::size_t i = 0; i < members[0].metrics.size(); ++i)
      if (members[k].metrics[i].name != members[0].metrics[i].name ||
          !same_bits(members[k].metrics[i], members[0].metrics[i]))
        return false;
  }
  return true;
}

std::vector<std::string> CaseEnsemble::metric_names() const {
  std::vector<std::string> names;
  for (const CaseResult& member : members)
    for (const Metric& m : member.metrics) {
      bool known = false;
      for (const std::string& n : names) known = known || n == m.name;
      if (!known) names.push_back(m.name);
    }
  return names;
}

std::vector<std::optional<Metric>> CaseEnsemble::rows(const std::string& metric) const {
  std::vector<std::optional<Metric>> out;
  for (const CaseResult& member : members) {
    const Metric* m = find(member, metric);
    out.push_back(m ? std::optional<Metric>(*m) : std::nullopt);
  }
  return out;
}

MemberFailures member_failures(const std::vector<std::optional<Metric>>& rows) {
  MemberFailures f;
  f.members = static_cast<int>(rows.size());
  for (const auto& r : rows)
    if (!r || !r->passed()) ++f.failing;
  return f;
}

std::string to_json_line(const CaseEnsemble& ensemble) {
  CaseResult first = ensemble.members.at(0);
  nlohmann::json line = nlohmann::json::parse(to_json_line(first));
  line["format"] = kEnsembleFormat;
  line["members"] = ensemble.members.size();
  line["requested_members"] = ensemble.requested_members;
  nlohmann::json& metrics = line["metrics"];
  for (const std::string& name : ensemble.metric_names()) {
    const std::vector<std::optional<Metric>> rows = ensemble.rows(name);
    nlohmann::json* row = nullptr;
    for (nlohmann::json& r : metrics)
      if (r["name"] == name) row = &r;
    if (row == nullptr) {  // only later members have it (member 0 lacked it): their fields
      for (const auto& r : rows)
        if (r && row == nullptr) {
          CaseResult one;
          one.metrics.push_back(*r);
          metrics.push_back(nlohmann::json::parse(to_json_line(one))["metrics"][0]);
          row = &metrics.back();
          (*row)["value"] = nullptr;
          (*row)["passed"] = nullptr;
        }
    }
    const bool check = (*row)["comparison"] != "report";
    const bool near = (*row)["comparison"] == "near";
    nlohmann::json values = nlohmann::json::array(), limits = nlohmann::json::array(),
                   targets = nlohmann::json::array();
    std::vector<double> finite;
    for (const auto& r : rows) {
      values.push_back(r ? number_or_string(r->value) : nlohmann::json(nullptr));
      limits.push_back(r && r->is_check() ? number_or_string(r->limit) : nlohmann::json(nullptr));
      targets.push_back(r && r->is_check() ? number_or_string(r->target) : nlohmann::json(nullptr));
      if (r) finite.push_back(r->value);
    }
    (*row)["member_values"] = values;
    if (check) (*row)["member_limits"] = limits;
    if (near) (*row)["member_targets"] = targets;
    row->erase("noise_band");
    const double band = noise_band_from_members(finite);
    if (rows.size() > 1 && std::isfinite(band)) (*row)["noise_band"] = band;
  }
  return line.dump();
}

}  // namespace gsph::validation
