// Adds the wall time of a scope to a running total (the per-stage times of the step):
//   { StageTimer timer(stage_times.density_solve_s); ... }
#pragma once
#include <chrono>

namespace gsph {

class StageTimer {
 public:
  explicit StageTimer(double& total_s) : total_s_(total_s) {}
  ~StageTimer() {
    total_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& total_s_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace gsph
