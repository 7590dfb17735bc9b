#include "validation/hydrostatic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include "io/atomic_file.h"
#include "sph/kernels.h"
#include "sim/initial_state.h"
#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"

namespace gsph::validation {

namespace {

// DFSPH's per-step pressure is the impulse that keeps this step's density error in tolerance, not
// a smooth field: on a resting column it alternates from step to step and carries a particle-scale
// pattern the SPH gradient does not see (the near-null space of A = -G^T G, docs/validation.md#implicit_pressure). The settled
// pressure is therefore taken as the mean over the last 0.1 s, kernel-interpolated (Shepard) at each
// particle; the raw per-particle values of the last step are reported beside it.
constexpr double kAveragingWindow_s = 0.1;

// The end state is judged over the last second, not on the last step: the settled column creeps
// chaotically, and one sample of that creep moves across a limit under a last-bit change of the
// input (docs/validation.md#hydrostatic).
constexpr double kEndStateWindow_s = 1.0;

struct EndStateMeans {
  double max_speed_sum = 0, max_speed_peak = 0;
  double compression_sum = 0, particle_compression_peak = -1e300;
  int samples = 0;
  void add(const sim::StepStats& stats) {
    max_speed_sum += stats.max_speed_m_s;
    max_speed_peak = std::max(max_speed_peak, stats.max_speed_m_s);
    compression_sum += stats.after_step.mean_compression_percent;
    particle_compression_peak = std::max(particle_compression_peak, stats.after_step.max_compression_percent);
    ++samples;
  }
};

struct WindowMean {
  std::vector<Vec3> position_m;  // by particle id
  std::vector<double> pressure_pa;
  int samples = 0;
};

void accumulate(const ParticleSet& fluid, WindowMean& mean) {
  if (mean.samples == 0) {
    mean.position_m.assign(fluid.size(), Vec3::Zero());
    mean.pressure_pa.assign(fluid.size(), 0.0);
  }
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    mean.position_m[fluid.id[i]] += fluid.position_m[i];
    mean.pressure_pa[fluid.id[i]] += fluid.pressure_pa[i];
  }
  ++mean.samples;
}

// p~_i = sum_j W_ij p_j / sum_j W_ij over all particles (self included): the SPH interpolant with
// Shepard normalisation (Monaghan 2005, Eq. 2.11). Brute force: the column has 2,000 particles.
std::vector<double> shepard_interpolated(const std::vector<Vec3>& x, const std::vector<double>& p,
                                         const sph::Kernel& kernel) {
  std::vector<double> smoothed(x.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < x.size(); ++i) {
    double weighted = 0, weight = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double w = kernel.value((x[i] - x[j]).norm());
      weighted += w * p[j];
      weight += w;
    }
    smoothed[i] = weighted / weight;
  }
  return smoothed;
}

// The free surface as the level where the kernel-interpolated density sum_j m_j W(x - x_j) falls
// to rho0 / 2 (on a flat lattice surface it lies half a spacing above the top layer), averaged
// over vertical lines at spacing 2r through the region more than h from the side walls. Found by
// bisection between the top layer and h above the highest particle; brute-force sums, as in
// shepard_interpolated.
double half_density_surface_m(std::span<const Vec3> x, std::span<const double> mass,
                              const sph::Kernel& kernel, double rho0, const Vec3& lo,
                              const Vec3& hi, double spacing) {
  const double h = kernel.support_radius_m();
  double top = -1e300;
  for (const Vec3& p : x) top = std::max(top, p.z());
  auto density_at = [&](const Vec3& point) {
    double rho = 0;
    for (std::size_t j = 0; j < x.size(); ++j) rho += mass[j] * kernel.value((point - x[j]).norm());
    return rho;
  };
  double sum = 0;
  int lines = 0;
  for (double px = lo.x() + h; px <= hi.x() - h + 1e-12; px += spacing)
    for (double py = lo.y() + h; py <= hi.y() - h + 1e-12; py += spacing) {
      double below = top - spacing, above = top + h;
      if (density_at({px, py, below}) < rho0 / 2) continue;  // no fluid under this line's top
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (below + above);
        (density_at({px, py, mid}) >= rho0 / 2 ? below : above) = mid;
      }
      sum += 0.5 * (below + above);
      ++lines;
    }
  return lines > 0 ? sum / lines : top;
}

struct L2 {
  double error2 = 0, exact2 = 0;
  void add(double value, double exact) {
    error2 += (value - exact) * (value - exact);
    exact2 += exact * exact;
  }
  double percent() const { return exact2 > 0 ? 100 * std::sqrt(error2 / exact2) : 1e300; }
};

}  // namespace

double hydrostatic_speed_limit_m_s(const sim::CaseSettings& settings) {
  const sim::FluidBlockSettings& block = settings.fluid_blocks.at(0);
  return 1e-3 * std::sqrt(settings.gravity_m_s2.norm() * (block.max_m.z() - block.min_m.z()));
}

HydrostaticMetrics measure_hydrostatic(const std::vector<std::string>& overrides,
                                       const std::string& plot_csv_path) {
  return measure_hydrostatic(load_shipped_case("hydrostatic", overrides), plot_csv_path);
}

HydrostaticMetrics measure_hydrostatic(const sim::CaseSettings& settings,
                                       const std::string& plot_csv_path, unsigned perturbation_seed) {
  ParticleSet start = sim::make_fluid_blocks(settings);
  perturb_for_ensemble(start.position_m, 2 * settings.fluid.particle_radius_m,
                       perturbation_seed != 0 ? perturbation_seed : ensemble_member());
  sim::Simulation simulation(settings, std::move(start));
  const double g = settings.gravity_m_s2.norm();
  const double rho0 = settings.fluid.rest_density_kg_m3;
  const double r = settings.fluid.particle_radius_m;
  const double h = sim::support_radius_m(settings.fluid);
  const double end = settings.time.end_time_s;
  const sph::Kernel kernel(settings.fluid.kernel, h);
  const Vec3 lo = settings.boundary.box_min_m, hi = settings.boundary.box_max_m;
  const double initial_surface_m = half_density_surface_m(
      simulation.fluid().position_m, simulation.fluid().mass_kg, kernel, rho0, lo, hi, 2 * r);
  std::vector<double> kinetic_energy;
  WindowMean window;
  EndStateMeans end_state;
  while (simulation.time_s() < end * (1 - 1e-12)) {
    const sim::StepStats& stats = simulation.step();
    kinetic_energy.push_back(kinetic_energy_j(simulation.fluid()));
    if (simulation.time_s() > end - kAveragingWindow_s) accumulate(simulation.fluid(), window);
    if (simulation.time_s() > end - kEndStateWindow_s) end_state.add(stats);
  }
  const ParticleSet& fluid = simulation.fluid();
  for (Vec3& x : window.position_m) x /= window.samples;
  for (double& p : window.pressure_pa) p /= window.samples;
  const std::vector<double> settled_pressure =
      shepard_interpolated(window.position_m, window.pressure_pa, kernel);

  HydrostaticMetrics m;
  // Settled surface H_s: the half-density level. The top layer's mean height plus r, the other
  // convention, is reported beside it: the summation density compresses the top layers (the top
  // layer settles at rho0 with half a neighbourhood), so it reads about 1.7 mm below the level
  // where the pressure extrapolates to zero.
  m.initial_surface_m = initial_surface_m;
  m.settled_height_m = half_density_surface_m(fluid.position_m, fluid.mass_kg, kernel, rho0, lo, hi, 2 * r);
  m.height_change_percent = 100 * std::abs(m.settled_height_m - initial_surface_m) / initial_surface_m;
  double top = -1e300;
  for (const Vec3& x : fluid.position_m) top = std::max(top, x.z());
  double sum = 0;
  int count = 0;
  for (const Vec3& x : fluid.position_m)
    if (x.z() > top - r) {
      sum += x.z();
      ++count;
    }
  m.top_layer_height_m = sum / count + r;
  auto interior = [&](const Vec3& x) {
    return x.x() > lo.x() + h && x.x() < hi.x() - h && x.y() > lo.y() + h && x.y() < hi.y() - h &&
           x.z() > lo.z() + h && x.z() < m.settled_height_m - h;
  };
  L2 settled, last_step;
  std::string csv = "z_m,p_pa,p_exact_pa,p_last_step_pa\n";
  char line[160];
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Vec3& x = fluid.position_m[i];
    if (interior(x)) last_step.add(fluid.pressure_pa[i], rho0 * g * (m.settled_height_m - x.z()));
  }
  for (std::size_t id = 0; id < window.position_m.size(); ++id) {
    const Vec3& x = window.position_m[id];
    if (!interior(x)) continue;
    const double exact = rho0 * g * (m.settled_height_m - x.z());
    settled.add(settled_pressure[id], exact);
    ++m.interior_particles;
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g\n", x.z(), settled_pressure[id], exact,
                  window.pressure_pa[id]);
    csv += line;
  }
  m.pressure_l2_error_percent = settled.percent();
  m.last_step_pressure_l2_error_percent = last_step.percent();
  m.final_density_error_percent = simulation.last_step().density.final_error_percent;
  const double samples = std::max(1, end_state.samples);
  m.end_mean_max_speed_m_s = end_state.max_speed_sum / samples;
  m.end_peak_max_speed_m_s = end_state.max_speed_peak;
  m.end_mean_density_error_after_step_percent = end_state.compression_sum / samples;
  m.end_peak_particle_compression_percent = end_state.particle_compression_peak;
  const std::size_t quarter = std::max<std::size_t>(1, kinetic_energy.size() / 4);
  double early = 0, late = 0;
  for (std::size_t k = 0; k < quarter; ++k) {
    early += kinetic_energy[k];
    late += kinetic_energy[kinetic_energy.size() - 1 - k];
  }
  m.late_to_early_kinetic_energy = early > 0 ? late / early : 0;
  m.final_max_speed_m_s = simulation.last_step().max_speed_m_s;
  m.speed_limit_m_s = hydrostatic_speed_limit_m_s(settings);
  if (!plot_csv_path.empty()) io::write_file_atomically(plot_csv_path, csv);
  return m;
}

CaseResult hydrostatic_result(const std::string& name, const sim::CaseSettings& settings,
                              const CaseOptions& options, bool judge_rest_speed) {
  CaseResult r;
  r.name = name;
  const std::string plot =
      options.report_dir.empty() ? "" : options.report_dir + "/" + name + "_pressure.csv";
  const HydrostaticMetrics m = measure_hydrostatic(settings, plot);
  const std::string cite = " (docs/validation.md#hydrostatic)";
  r.at_most("pressure_l2_error_percent", m.pressure_l2_error_percent, 2.0,
            "interior pressure vs rho0 |g| (H_s - z), relative L2 <= 2 % (pressure: mean of the "
            "last 0.1 s, kernel-interpolated)" + cite);
  r.report("last_step_pressure_l2_error_percent", m.last_step_pressure_l2_error_percent,
           "the same, raw per-particle pressure of the last step");
  r.at_most("mean_density_error_after_step_percent", m.end_mean_density_error_after_step_percent,
            settings.solver.density.max_density_error_percent,
            "the state each step leaves keeps the solver tolerance (mean of the last second); "
            "catches a prediction that advection or the walls do not honour" + cite);
  r.report("peak_particle_compression_percent", m.end_peak_particle_compression_percent,
           "largest (rho_i - rho0) / rho0 of one particle in the last second");
  r.report("final_density_error_percent", m.final_density_error_percent,
           "the last density solve's own predicted error (its exit condition)");
  r.at_most("height_change_percent", m.height_change_percent, 1.0,
            "volume (column height) change <= 1 % (H_s against its initial value)" + cite);
  r.at_most("late_to_early_kinetic_energy", m.late_to_early_kinetic_energy, 1.0,
            "kinetic energy decays (last quarter of the run below the first)" + cite);
  if (judge_rest_speed)
    r.at_most("mean_max_speed_last_second_m_s", m.end_mean_max_speed_m_s, m.speed_limit_m_s,
              "at rest: largest speed, averaged over the last second, <= 1e-3 sqrt(|g| H)" + cite);
  else
    r.report("mean_max_speed_last_second_m_s", m.end_mean_max_speed_m_s,
             "the creep of one packing (a 1e-14 change of gravity doubles it): judged over an "
             "ensemble in hydrostatic_ensemble");
  r.report("peak_max_speed_last_second_m_s", m.end_peak_max_speed_m_s,
           "largest speed in the last second");
  r.report("final_max_speed_m_s", m.final_max_speed_m_s, "largest speed after the last step");
  r.report("settled_height_m", m.settled_height_m,
           "H_s: level where the interpolated density falls to rho0 / 2");
  r.report("initial_surface_m", m.initial_surface_m, "the same on the initial lattice");
  r.report("top_layer_height_m", m.top_layer_height_m, "mean height of the top layer + r");
  r.report("interior_particles", m.interior_particles, "more than h from walls and surface");
  if (!plot.empty()) r.notes.push_back("plot data (z, p, p_exact): " + plot);
  return r;
}

CaseResult run_hydrostatic(const CaseOptions& options) {
  return hydrostatic_result("hydrostatic", load_shipped_case("hydrostatic"), options, false);
}

CaseResult run_hydrostatic_water(const CaseOptions& options) {
  return hydrostatic_result("hydrostatic_water",
                            load_shipped_case("hydrostatic", {"fluid.kinematic_viscosity_m2_s=1e-6"}),
                            options, true);
}

CaseResult run_hydrostatic_default_configuration(const CaseOptions& options) {
  return hydrostatic_result("hydrostatic_default_configuration",
                            with_configuration_of("default", load_shipped_case("hydrostatic")), options,
                            true);
}

CaseResult run_hydrostatic_paper_configuration(const CaseOptions& options) {
  return hydrostatic_result("hydrostatic_paper_configuration",
                            with_configuration_of("paper", load_shipped_case("hydrostatic")), options,
                            true);
}

CaseResult run_hydrostatic_ensemble(const CaseOptions&) {
  CaseResult r;
  r.name = "hydrostatic_ensemble";
  const sim::CaseSettings settings = load_shipped_case("hydrostatic");
  // The case itself and two perturbed starts; a noise-ensemble member k runs three others.
  const unsigned first = 3 * ensemble_member();
  std::vector<HydrostaticMetrics> runs;
  for (unsigned seed = first; seed < first + 3; ++seed)
    runs.push_back(measure_hydrostatic(settings, "", seed));
  const std::string cite = " (docs/validation.md#hydrostatic_ensemble)";
  auto judge = [&](const std::string& name, double HydrostaticMetrics::*field, double limit,
                   const std::string& what) {
    double sum = 0, lo = 1e300, hi = -1e300;
    for (const HydrostaticMetrics& m : runs) {
      sum += m.*field;
      lo = std::min(lo, m.*field);
      hi = std::max(hi, m.*field);
    }
    r.at_most(name + ".ensemble_mean", sum / runs.size(), limit, what + ", mean of 3 starts" + cite);
    r.report(name + ".ensemble_min", lo, "smallest of the 3 starts");
    r.report(name + ".ensemble_max", hi, "largest of the 3 starts");
  };
  judge("pressure_l2_error_percent", &HydrostaticMetrics::pressure_l2_error_percent, 2.0,
        "interior pressure vs rho0 |g| (H_s - z), relative L2 <= 2 %");
  judge("mean_density_error_after_step_percent",
        &HydrostaticMetrics::end_mean_density_error_after_step_percent,
        settings.solver.density.max_density_error_percent, "the state a step leaves, last second");
  judge("height_change_percent", &HydrostaticMetrics::height_change_percent, 1.0,
        "column height change <= 1 %");
  judge("mean_max_speed_last_second_m_s", &HydrostaticMetrics::end_mean_max_speed_m_s,
        hydrostatic_speed_limit_m_s(settings), "at rest: largest speed over the last second <= 1e-3 sqrt(|g| H)");
  return r;
}

}  // namespace gsph::validation
