// One row of stats.csv: what one DFSPH step did (both solves, speed, CFL number).
#pragma once
#include "sph/solve_report.h"

namespace gsph::sim {

struct StepStats {
  long step = 0;        // 1 for the first step
  double time_s = 0;    // simulated time at the end of the step
  double dt_s = 0;
  sph::SolveReport divergence;  // at the end of the step, new positions (BK17 Algorithm 1)
  sph::SolveReport density;
  double max_speed_m_s = 0;     // after the step
  double cfl_number = 0;        // max_speed * dt / (2r)
};

}  // namespace gsph::sim
