#include "io/case_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace gsph::io {

namespace {
std::string shorten(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}
}  // namespace

JsonFieldReader::JsonFieldReader(const nlohmann::json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {}

const nlohmann::json* JsonFieldReader::take(const char* key) {
  allowed_.emplace_back(key);
  const auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

void JsonFieldReader::fail(const char* key, const std::string& expected,
                           const nlohmann::json& found) const {
  throw InputError(file_, key_path(key), expected, shorten(found));
}

void JsonFieldReader::number(const char* key, double& value, Range range, const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  if (!found->is_number() || !range.contains(found->get<double>()))
    fail(key, range.describe(), *found);
  value = found->get<double>();
}

void JsonFieldReader::integer(const char* key, int& value, Range range, const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  const std::string expected = "an integer" + range.describe().substr(8);
  if (!found->is_number_integer() || !range.contains(found->get<double>()))
    fail(key, expected, *found);
  value = found->get<int>();
}

void JsonFieldReader::boolean(const char* key, bool& value, const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  if (!found->is_boolean()) fail(key, "true or false", *found);
  value = found->get<bool>();
}

void JsonFieldReader::text(const char* key, std::string& value, const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  if (!found->is_string()) fail(key, "a string", *found);
  value = found->get<std::string>();
}

void JsonFieldReader::vec3(const char* key, Vec3& value, Range range, const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  const std::string expected = "an array of 3 numbers, each " + range.describe().substr(2);
  if (!found->is_array() || found->size() != 3) fail(key, expected, *found);
  Vec3 parsed;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& c = (*found)[k];
    if (!c.is_number() || !range.contains(c.get<double>())) fail(key, expected, *found);
    parsed[k] = c.get<double>();
  }
  value = parsed;
}

void JsonFieldReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(allowed_.begin(), allowed_.end(), it.key()) != allowed_.end()) continue;
    std::string allowed;
    for (const std::string& k : allowed_) allowed += (allowed.empty() ? "" : ", ") + k;
    const std::string where = path_.empty() ? "the case" : "\"" + path_ + "\"";
    throw InputError(file_ + ": \"" + it.key() + "\": unknown key in " + where +
                     "; allowed: " + allowed);
  }
}

nlohmann::json parse_json_text(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (1e999)
    throw InputError(file + ": not valid JSON: " + e.what());
  }
}

nlohmann::json parse_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), path);
}

void apply_override(nlohmann::json& root, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw InputError("--set", assignment, "key.path=value", assignment);
  const std::string path = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    value = text;  // a bare word such as wendland_c2 is a string
  } catch (const nlohmann::json::out_of_range& e) {
    throw InputError("--set", path, "a value within the range of a double", text + " (" + e.what() + ")");
  }
  nlohmann::json* node = &root;
  std::stringstream parts(path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].empty()) throw InputError("--set", path, "a dotted key path like solver.dt_s", path);
    if (!node->is_object()) throw InputError("--set", path, "a path through objects", node->dump());
    if (k + 1 == keys.size()) {
      (*node)[keys[k]] = value;
    } else {
      node = &(*node)[keys[k]];
      if (node->is_null()) *node = nlohmann::json::object();
    }
  }
}

std::string describe_as_markdown(const std::vector<FieldDescriber::Row>& rows) {
  std::string out = "| key | type | default | accepted | unit / meaning |\n|---|---|---|---|---|\n";
  auto cell = [](std::string text) {
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.replace(at, 1, "\\|");
    return text;
  };
  for (const auto& r : rows)
    out += "| `" + r.key + "` | " + r.kind + " | `" + cell(r.default_value) + "` | " + cell(r.accepted) +
           " | " + cell(r.unit) + " |\n";
  return out;
}

}  // namespace gsph::io
