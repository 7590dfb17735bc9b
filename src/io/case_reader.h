// Reads and writes settings structs from case-file JSON through their visit_fields functions
// (core/settings_fields.h). Every error names the file, the key path and what was expected;
// unknown keys are errors that list the allowed keys.
#pragma once
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/errors.h"
#include "core/settings_fields.h"
#include "core/types.h"

namespace gsph::io {

class JsonFieldReader {
 public:
  // `object` must outlive the reader; `path` is the key path of `object` ("" for the root).
  JsonFieldReader(const nlohmann::json& object, std::string file, std::string path);

  void number(const char* key, double& value, Range range, const char* unit);
  void integer(const char* key, int& value, Range range, const char* unit);
  void boolean(const char* key, bool& value, const char* doc);
  void text(const char* key, std::string& value, const char* doc);
  void vec3(const char* key, Vec3& value, Range range, const char* unit);

  template <class E, std::size_t N>
  void choice(const char* key, E& value, const EnumName<E> (&choices)[N], const char* doc);

  template <class S>
  void section(const char* key, S& settings);

  template <class S>
  void list(const char* key, std::vector<S>& items);

  // Throws if the object has keys no visit asked for. Called by read_settings.
  void finish() const;

  const std::string& file() const { return file_; }
  std::string key_path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const nlohmann::json* take(const char* key);  // nullptr if absent
  [[noreturn]] void fail(const char* key, const std::string& expected,
                         const nlohmann::json& found) const;

  const nlohmann::json& object_;
  std::string file_;
  std::string path_;
  std::vector<std::string> allowed_;
};

// Builds the JSON of a settings struct (the effective case written into a run directory).
class JsonFieldWriter {
 public:
  void number(const char* key, double& value, Range, const char*) { json_[key] = value; }
  void integer(const char* key, int& value, Range, const char*) { json_[key] = value; }
  void boolean(const char* key, bool& value, const char*) { json_[key] = value; }
  void text(const char* key, std::string& value, const char*) { json_[key] = value; }
  void vec3(const char* key, Vec3& value, Range, const char*) {
    json_[key] = {value.x(), value.y(), value.z()};
  }
  template <class E, std::size_t N>
  void choice(const char* key, E& value, const EnumName<E> (&choices)[N], const char*) {
    for (const auto& [name, option] : choices)
      if (option == value) json_[key] = name;
  }
  template <class S>
  void section(const char* key, S& settings) {
    JsonFieldWriter sub;
    visit_fields(sub, settings);
    json_[key] = sub.json_;
  }
  template <class S>
  void list(const char* key, std::vector<S>& items) {
    nlohmann::json array = nlohmann::json::array();
    for (S& item : items) {
      JsonFieldWriter sub;
      visit_fields(sub, item);
      array.push_back(sub.json_);
    }
    json_[key] = array;
  }
  const nlohmann::json& json() const { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// Lists every key of a settings struct with its type, default, accepted values and unit: the
// case-file reference (`gsph info --case-reference`).
class FieldDescriber {
 public:
  struct Row {
    std::string key;       // dotted path; list items as key[].sub
    std::string kind;      // number, integer, boolean, string, vec3, choice, list
    std::string default_value;
    std::string accepted;  // range or choices
    std::string unit;      // unit and/or meaning
  };

  explicit FieldDescriber(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void number(const char* key, double& value, Range range, const char* unit) {
    add(key, "number", nlohmann::json(value).dump(), range.interval(), unit);
  }
  void integer(const char* key, int& value, Range range, const char* unit) {
    add(key, "integer", std::to_string(value), range.interval(), unit);
  }
  void boolean(const char* key, bool& value, const char* doc) {
    add(key, "boolean", value ? "true" : "false", "true, false", doc);
  }
  void text(const char* key, std::string& value, const char* doc) {
    add(key, "string", nlohmann::json(value).dump(), "", doc);
  }
  void vec3(const char* key, Vec3& value, Range range, const char* unit) {
    add(key, "vec3", nlohmann::json({value.x(), value.y(), value.z()}).dump(),
        "each " + range.interval(), unit);
  }
  template <class E, std::size_t N>
  void choice(const char* key, E& value, const EnumName<E> (&choices)[N], const char* doc) {
    std::string names, current;
    for (const auto& [name, option] : choices) {
      names += (names.empty() ? "" : ", ") + std::string(name);
      if (option == value) current = name;
    }
    add(key, "choice", current, names, doc);
  }
  template <class S>
  void section(const char* key, S& settings) {
    FieldDescriber sub(path(key));
    visit_fields(sub, settings);
    rows_.insert(rows_.end(), sub.rows_.begin(), sub.rows_.end());
  }
  template <class S>
  void list(const char* key, std::vector<S>& items) {
    add(key, "list", std::to_string(items.size()) + " item(s)", "array of objects:", "");
    S item{};
    FieldDescriber sub(path(key) + "[]");
    visit_fields(sub, item);
    rows_.insert(rows_.end(), sub.rows_.begin(), sub.rows_.end());
  }
  const std::vector<Row>& rows() const { return rows_; }

 private:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  void add(const char* key, std::string kind, std::string def, std::string accepted, const char* unit) {
    rows_.push_back({path(key), std::move(kind), std::move(def), std::move(accepted), unit});
  }

  std::string prefix_;
  std::vector<Row> rows_;
};

// The rows as a Markdown table (key, type, default, accepted, unit / meaning).
std::string describe_as_markdown(const std::vector<FieldDescriber::Row>& rows);

// Reads `settings` from `object` (keys absent keep their defaults).
template <class S>
void read_settings(const nlohmann::json& object, const std::string& file, const std::string& path,
                   S& settings) {
  JsonFieldReader reader(object, file, path);
  visit_fields(reader, settings);
  reader.finish();
}

template <class S>
nlohmann::json write_settings(S settings) {
  JsonFieldWriter writer;
  visit_fields(writer, settings);
  return writer.json();
}

// Parses a file as JSON; InputError with line/column on a syntax error, or if it cannot be read.
nlohmann::json parse_json_file(const std::string& path);
// The same for JSON text in memory; `file` names it in the message.
nlohmann::json parse_json_text(std::string_view text, const std::string& file);

// Applies `--set key.path=value` to a case JSON. The value is parsed as JSON when it can be
// (numbers, true/false, arrays, quoted strings) and taken as a plain string otherwise.
void apply_override(nlohmann::json& root, const std::string& assignment);

template <class E, std::size_t N>
void JsonFieldReader::choice(const char* key, E& value, const EnumName<E> (&choices)[N],
                             const char*) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  std::string names;
  for (const auto& [name, option] : choices) {
    if (found->is_string() && found->get<std::string>() == name) {
      value = option;
      return;
    }
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  fail(key, "one of " + names, *found);
}

template <class S>
void JsonFieldReader::section(const char* key, S& settings) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  if (!found->is_object()) fail(key, "an object", *found);
  read_settings(*found, file_, key_path(key), settings);
}

template <class S>
void JsonFieldReader::list(const char* key, std::vector<S>& items) {
  const nlohmann::json* found = take(key);
  if (found == nullptr) return;
  if (!found->is_array()) fail(key, "an array of objects", *found);
  items.clear();
  for (std::size_t k = 0; k < found->size(); ++k) {
    const std::string item_path = key_path(key) + "[" + std::to_string(k) + "]";
    if (!(*found)[k].is_object())
      throw InputError(file_, item_path, "an object", (*found)[k].dump());
    S item{};
    read_settings((*found)[k], file_, item_path, item);
    items.push_back(item);
  }
}

}  // namespace gsph::io
