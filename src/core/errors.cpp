#include "core/errors.h"

#include <sstream>

namespace gsph {

namespace {
std::string format_input_error(const std::string& file, const std::string& field,
                               const std::string& expected, const std::string& found) {
  std::ostringstream out;
  if (!file.empty()) out << file << ": ";
  if (!field.empty()) out << '"' << field << "\": ";
  out << "expected " << expected;
  if (!found.empty()) out << ", got " << found;
  return out.str();
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& field,
                       const std::string& expected, const std::string& found)
    : std::runtime_error(format_input_error(file, field, expected, found)) {}

void check_failed(const char* condition, const std::string& message, const char* file, int line) {
  std::ostringstream out;
  out << "internal check failed at " << file << ':' << line << ": " << condition << " (" << message
      << ')';
  throw std::logic_error(out.str());
}

}  // namespace gsph
