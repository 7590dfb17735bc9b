#include "sim/run_directory.h"

#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "io/atomic_file.h"

namespace gsph::sim {

void open_run_directory(const std::string& run_dir, const nlohmann::json& effective_case) {
  std::error_code error;
  std::filesystem::create_directories(run_dir, error);
  if (error)
    throw InputError(run_dir, "-o", "a directory that can be created", error.message());
  io::write_file_atomically(run_dir + "/case.json", effective_case.dump(2) + "\n");
}

std::string stats_csv(const RunRecord& record) {
  std::string out =
      "step,time_s,dt_s,divergence_iterations,divergence_error_percent,density_iterations,"
      "density_error_percent,max_speed_m_s,cfl_number\n";
  char line[512];
  for (const StepStats& s : record.steps) {
    std::snprintf(line, sizeof line, "%ld,%.17g,%.17g,%d,%.9g,%d,%.9g,%.9g,%.9g\n", s.step,
                  s.time_s, s.dt_s, s.divergence.iterations, s.divergence.final_error_percent,
                  s.density.iterations, s.density.final_error_percent, s.max_speed_m_s,
                  s.cfl_number);
    out += line;
  }
  return out;
}

std::string residual_history_csv(const RunRecord& record) {
  std::string out = "step,solve,iteration,error_percent\n";
  char line[256];
  for (const ResidualHistory& h : record.histories) {
    for (std::size_t k = 0; k < h.divergence_error_percent.size(); ++k) {
      std::snprintf(line, sizeof line, "%ld,divergence,%zu,%.9g\n", h.step, k + 1,
                    h.divergence_error_percent[k]);
      out += line;
    }
    for (std::size_t k = 0; k < h.density_error_percent.size(); ++k) {
      std::snprintf(line, sizeof line, "%ld,density,%zu,%.9g\n", h.step, k + 1,
                    h.density_error_percent[k]);
      out += line;
    }
  }
  return out;
}

void write_run_files(const std::string& run_dir, const RunRecord& record) {
  io::write_file_atomically(run_dir + "/stats.csv", stats_csv(record));
  io::write_file_atomically(run_dir + "/residual_history.csv", residual_history_csv(record));
  io::write_file_atomically(run_dir + "/summary.json", record.summary.dump(2) + "\n");
}

}  // namespace gsph::sim
