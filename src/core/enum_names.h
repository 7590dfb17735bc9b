// The case-file names of an enum's values, listed once per enum: the case reader's choice() reads
// and writes them, name_of() prints them (reports, metric names).
#pragma once
#include <cstddef>
#include <utility>

namespace gsph {

template <class E>
using EnumName = std::pair<const char*, E>;

// The name of `value` in `names`; "?" for a value the table leaves out.
template <class E, std::size_t N>
constexpr const char* name_of(const EnumName<E> (&names)[N], E value) {
  for (const auto& [name, option] : names)
    if (option == value) return name;
  return "?";
}

}  // namespace gsph
