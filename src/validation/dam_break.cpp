#include "validation/dam_break.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"

namespace gsph::validation {

namespace {

constexpr double column_width_m = kDamBreakColumnWidth_m;

// Particle layers across the quasi-2D slab. The two side walls reach two layers each (h = 4r), and
// a slab they dominate collapses differently (measured, n = 20 / 30 particles across the column):
//   layers                   4              8              12             16
//   RMS error of H           0.059 / 0.053  0.037 / 0.035  0.026 / 0.024  0.029 / 0.021
//   best time shift of T    -0.16 / -0.14   0.07 / 0.08    0.16 / 0.17    0.20 / 0.21
// H stops changing from 12 layers on (within 0.003); the front keeps slowing a little.
constexpr int slab_layers = 12;

struct Table {
  std::vector<double> x, y;
};

// Reads the CSV block that follows the header line `header` ("T,Z" or "tau,H") in the data file.
Table read_table(const std::string& path, const std::string& header) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the reference data");
  std::string line;
  Table t;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == header) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    double a, b;
    char comma;
    std::istringstream row(line);
    if (!(row >> a >> comma >> b) || comma != ',') break;
    t.x.push_back(a);
    t.y.push_back(b);
  }
  GSPH_CHECK(!t.x.empty(), "the shipped data file has both tables");
  return t;
}

// First time the series reaches `value` (linear interpolation between steps); NaN if never.
double first_crossing(const std::vector<double>& t, const std::vector<double>& y, double value) {
  for (std::size_t k = 1; k < y.size(); ++k)
    if (y[k] >= value && y[k - 1] < value)
      return t[k - 1] + (t[k] - t[k - 1]) * (value - y[k - 1]) / (y[k] - y[k - 1]);
  return NAN;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] >= at) return y[k - 1] + (y[k] - y[k - 1]) * (at - t[k - 1]) / (t[k] - t[k - 1]);
  return NAN;
}

}  // namespace

DamBreakMetrics measure_dam_break(int particles_across, const std::string& csv_prefix,
                                  const std::string& configuration) {
  const double a = column_width_m;
  const double r = a / (2.0 * particles_across);
  const double slab = slab_layers * 2 * r;
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "fluid_blocks=[{\"min_m\":[0,0,0],\"max_m\":[%.17g,%.17g,%.17g]}]", a, slab, 2 * a);
  std::vector<std::string> overrides = {"fluid.particle_radius_m=" + std::to_string(r), buffer};
  std::snprintf(buffer, sizeof buffer, "boundary.box_max_m=[%.17g,%.17g,%.17g]", 6 * a, slab, 2.5 * a);
  overrides.push_back(buffer);
  sim::CaseSettings settings = load_shipped_case("dam_break", overrides);
  if (!configuration.empty()) settings = with_configuration_of(configuration, settings);
  sim::Simulation simulation(settings, ensemble_start(settings));
  const double g = settings.gravity_m_s2.norm();
  DamBreakSeries series;
  const double end = settings.time.end_time_s;
  while (simulation.time_s() < end * (1 - 1e-12)) {
    simulation.step();
    double front = 0, height = 0;
    for (const Vec3& x : simulation.fluid().position_m) {
      front = std::max(front, x.x() + r);
      // Residual column: particles within two spacings of the back wall.
      if (x.x() < 4 * r) height = std::max(height, x.z() + r);
    }
    series.t_s.push_back(simulation.time_s());
    series.front_m.push_back(front);
    series.height_m.push_back(height);
  }
  DamBreakMetrics m;
  m.particles_across = particles_across;
  const std::string data = std::string(GSPH_VALIDATION_DATA_DIR) + "/martin_moyce_1952.md";
  const Table front_table = read_table(data, "T,Z");
  const Table height_table = read_table(data, "tau,H");
  // Dimensionless: T = t sqrt(2g/a), Z = z/a; tau = t sqrt(g/a), H = h/(2a) (the data file).
  std::vector<double> T, Z, tau, H;
  for (std::size_t k = 0; k < series.t_s.size(); ++k) {
    T.push_back(series.t_s[k] * std::sqrt(2 * g / a));
    Z.push_back(series.front_m[k] / a);
    tau.push_back(series.t_s[k] * std::sqrt(g / a));
    H.push_back(series.height_m[k] / (2 * a));
  }
  std::vector<double> difference, experiment;
  for (std::size_t k = 0; k < front_table.x.size(); ++k) {
    const double mark = front_table.y[k];
    if (mark < 2.0 || mark > 4.11 + 1e-9) continue;  // marks of the collapse phase (docs/validation.md#dam_break)
    const double t_sim = first_crossing(T, Z, mark);
    difference.push_back(std::isfinite(t_sim) ? t_sim - front_table.x[k] : 1e3);
    experiment.push_back(front_table.x[k]);
  }
  m.front_marks = static_cast<int>(difference.size());
  double sum2 = 0, weighted = 0, weights = 0;
  for (std::size_t k = 0; k < difference.size(); ++k) {
    sum2 += std::pow(difference[k] / experiment[k], 2);
    weighted += difference[k] / (experiment[k] * experiment[k]);
    weights += 1 / (experiment[k] * experiment[k]);
  }
  m.rms_relative_T_error = std::sqrt(sum2 / m.front_marks);
  // min_s sum ((d_k + s)/T_k)^2  =>  s = -sum d_k/T_k^2 / sum 1/T_k^2
  m.best_shift_T = -weighted / weights;
  double shifted2 = 0;
  for (std::size_t k = 0; k < difference.size(); ++k)
    shifted2 += std::pow((difference[k] + m.best_shift_T) / experiment[k], 2);
  m.rms_relative_T_error_shifted = std::sqrt(shifted2 / m.front_marks);
  double h2 = 0;
  for (std::size_t k = 0; k < height_table.x.size(); ++k) {
    if (height_table.x[k] > 3.44 + 1e-9) continue;
    const double h_sim = interpolate(tau, H, height_table.x[k]);
    h2 += std::isfinite(h_sim) ? std::pow(h_sim - height_table.y[k], 2) : 1.0;
    ++m.height_marks;
  }
  m.rms_H_error = std::sqrt(h2 / m.height_marks);
  if (!csv_prefix.empty()) {
    std::string front_csv = "T,Z\n", height_csv = "tau,H\n";
    char line[96];
    for (std::size_t k = 0; k < T.size(); ++k) {
      std::snprintf(line, sizeof line, "%.6g,%.6g\n", T[k], Z[k]);
      front_csv += line;
      std::snprintf(line, sizeof line, "%.6g,%.6g\n", tau[k], H[k]);
      height_csv += line;
    }
    io::write_file_atomically(csv_prefix + "_front.csv", front_csv);
    io::write_file_atomically(csv_prefix + "_height.csv", height_csv);
  }
  return m;
}

namespace {

CaseResult dam_break_result(const std::string& name, const std::string& configuration,
                            const CaseOptions& options) {
  CaseResult r;
  r.name = name;
  const std::string cite = " (docs/validation.md#dam_break; data: validation/data/martin_moyce_1952.md)";
  for (int across : {20, 30}) {
    const std::string prefix = options.report_dir.empty()
                                   ? ""
                                   : options.report_dir + "/" + name + "_n" + std::to_string(across);
    const DamBreakMetrics m = measure_dam_break(across, prefix, configuration);
    const std::string k = "n" + std::to_string(across) + ".";
    r.at_most(k + "rms_relative_T_error_no_shift", m.rms_relative_T_error, 0.10,
              "RMS relative error in T <= 10 % over marks 2 <= Z <= 4.11" + cite);
    r.report(k + "best_time_shift_T", m.best_shift_T,
             "shift minimising the RMS (the gate opening delays the experiment)");
    r.report(k + "rms_relative_T_error_best_shift", m.rms_relative_T_error_shifted,
             "with the best shift");
    r.at_most(k + "rms_H_error", m.rms_H_error, 0.05,
              "residual column height RMS error <= 0.05 for tau <= 3.44" + cite);
    if (!prefix.empty()) r.notes.push_back("series: " + prefix + "_front.csv, " + prefix + "_height.csv");
  }
  return r;
}

}  // namespace

CaseResult run_dam_break(const CaseOptions& options) {
  return dam_break_result("dam_break", "", options);
}

CaseResult run_dam_break_default_configuration(const CaseOptions& options) {
  return dam_break_result("dam_break_default_configuration", "default", options);
}

CaseResult run_dam_break_paper_configuration(const CaseOptions& options) {
  return dam_break_result("dam_break_paper_configuration", "paper", options);
}

}  // namespace gsph::validation
