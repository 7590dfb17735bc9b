// How a settings struct declares its case-file keys: a visit function lists each field once, with
// its JSON key, allowed range and unit, and io/case_file turns that into a reader (with errors for
// unknown keys, wrong types and out-of-range values) and a writer (the effective case.json).
//
//   template <class V> void visit_fields(V& v, DivergenceSolveSettings& s) {
//     v.number("max_divergence_error_percent", s.max_divergence_error_percent,
//              Range::open_closed(0, 100), "% of rho0 per step");
//   }
#pragma once
#include <limits>
#include <string>

namespace gsph {

// An interval of accepted numbers; each end open or closed.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range any() { return {}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }

  bool contains(double x) const {
    if (!(x == x)) return false;  // NaN is never in range
    const bool above = min_open ? x > min : x >= min;
    const bool below = max_open ? x < max : x <= max;
    return above && below;
  }
  // "a number in (0, 100]"
  std::string describe() const;
  // "(0, 100]", or "any" for the whole real line
  std::string interval() const;
};

}  // namespace gsph
