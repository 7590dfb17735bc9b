#include "core/settings_fields.h"

#include <cmath>
#include <sstream>

namespace gsph {

namespace {
std::string bound(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << x;
  return out.str();
}
}  // namespace

std::string Range::interval() const {
  if (std::isinf(min) && std::isinf(max)) return "any";
  return std::string(min_open ? "(" : "[") + bound(min) + ", " + bound(max) + (max_open ? ")" : "]");
}

std::string Range::describe() const {
  if (std::isinf(min) && std::isinf(max)) return "a number";
  return "a number in " + interval();
}

}  // namespace gsph
