// Progress reporting for long runs: a redrawn bar with ETA on a terminal, plain periodic lines in
// logs (so a CI log or a redirected file stays readable).
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace gsph {

class Progress {
 public:
  // total: the number of work units (steps); label: what is counted ("step").
  Progress(std::string label, long total, std::FILE* out = stderr);
  // Reports that `done` units are finished; `detail` is appended (e.g. "t=0.12 s it=3/2").
  void update(long done, const std::string& detail);
  void finish(const std::string& detail);

 private:
  std::string label_;
  long total_;
  std::FILE* out_;
  bool is_terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace gsph
