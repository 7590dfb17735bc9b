#include "sim/run_directory.h"

#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "sim/run_checkpoint.h"

namespace gsph::sim {

void open_run_directory(const std::string& run_dir, const nlohmann::json& effective_case) {
  std::error_code error;
  std::filesystem::create_directories(run_dir, error);
  if (error)
    throw InputError(run_dir, "-o", "a directory that can be created", error.message());
  io::write_file_atomically(run_dir + "/case.json", effective_case.dump(2) + "\n");
}

std::string stats_csv(const RunRecord& record) {
  const io::Table table = stats_table(record.steps);  // one column list for the CSV and the archive
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    out += (c ? "," : "") + table.columns[c];
  out += '\n';
  char cell[40];
  for (const std::vector<double>& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      // time_s and dt_s in full precision (they accumulate); the rest to 9 digits.
      std::snprintf(cell, sizeof cell, c == 1 || c == 2 ? "%s%.17g" : "%s%.9g", c ? "," : "", row[c]);
      out += cell;
    }
    out += '\n';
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
