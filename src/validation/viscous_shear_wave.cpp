#include "validation/viscous_shear_wave.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/errors.h"
#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "validation/case_files.h"
#include "validation/ensemble.h"
#include "validation/shear_mode_lattice_rate.h"

namespace gsph::validation {

namespace {

// Slope of the least-squares line through (t_n, y_n).
double least_squares_slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

struct CoreSeries {
  std::vector<Index> ids;
  std::vector<double> log_amplitude;
  double max_displacement_m = 0;
};

}  // namespace

std::vector<ShearWaveMetrics> measure_viscous_shear_wave(const std::vector<std::string>& overrides,
                                                         const std::vector<ShearWaveCore>& cores) {
  const sim::CaseSettings settings = load_shipped_case("viscous_shear_wave", overrides);
  GSPH_CHECK(settings.fluid_blocks.size() == 1, "cases/viscous_shear_wave.json has one block");
  const Vec3 lo = settings.fluid_blocks[0].min_m, hi = settings.fluid_blocks[0].max_m;
  const double spacing = 2 * settings.fluid.particle_radius_m;
  const double k = 2 * std::numbers::pi / (hi.z() - lo.z());  // one wavelength across the height
  auto mode = [&](const Vec3& x) { return std::cos(k * (x.z() - lo.z())); };

  sim::Simulation simulation(settings, ensemble_start(settings));
  ParticleSet& fluid = simulation.fluid();
  const std::vector<Vec3> start = fluid.position_m;  // by id: ids are the initial indices
  for (std::size_t i = 0; i < fluid.size(); ++i)
    fluid.velocity_m_s[i] = Vec3(kShearWaveAmplitude_m_s * mode(fluid.position_m[i]), 0, 0);

  std::vector<CoreSeries> series(cores.size());
  for (std::size_t c = 0; c < cores.size(); ++c) {
    const Vec3 margin = spacing * Vec3(cores[c].x_margin_spacings, cores[c].y_margin_spacings,
                                       cores[c].z_margin_spacings);
    for (std::size_t i = 0; i < fluid.size(); ++i)
      if (((start[i] - lo).array() >= margin.array()).all() &&
          ((hi - start[i]).array() >= margin.array()).all())
        series[c].ids.push_back(fluid.id[i]);
    GSPH_CHECK(!series[c].ids.empty(), "the core holds particles");
  }
  std::vector<double> times;
  std::vector<Index> slot_of_id(fluid.size());
  auto sample = [&]() {
    for (std::size_t i = 0; i < fluid.size(); ++i) slot_of_id[fluid.id[i]] = static_cast<Index>(i);
    times.push_back(simulation.time_s());
    for (CoreSeries& s : series) {
      double projection = 0, norm = 0;  // A = sum v_x cos / sum cos^2
      for (Index id : s.ids) {
        const Index i = slot_of_id[id];
        const double c = mode(fluid.position_m[i]);
        projection += fluid.velocity_m_s[i].x() * c;
        norm += c * c;
        const double moved = (fluid.position_m[i] - start[id]).norm();
        s.max_displacement_m = std::max(s.max_displacement_m, moved);
      }
      s.log_amplitude.push_back(std::log(projection / norm));
    }
  };
  auto momentum = [&]() {
    Vec3 p = Vec3::Zero();
    double scale = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      p += fluid.mass_kg[i] * fluid.velocity_m_s[i];
      scale += fluid.mass_kg[i] * fluid.velocity_m_s[i].norm();
    }
    return std::pair{p, scale};
  };

  double max_momentum_change = 0;
  sample();
  Vec3 previous_momentum = momentum().first;
  while (simulation.time_s() < settings.time.end_time_s * (1 - 1e-12)) {
    simulation.step();
    sample();
    const auto [p, scale] = momentum();
    max_momentum_change = std::max(max_momentum_change, (p - previous_momentum).norm() / scale);
    previous_momentum = p;
  }

  const double nu = settings.fluid.kinematic_viscosity_m2_s;
  const ShearModeLattice lattice{settings.fluid.kernel, simulation.kernel().support_radius_m(),
                                 settings.fluid.particle_radius_m, nu, k};
  std::array<int, 3> counts;  // lattice points per axis, as sim::make_fluid_blocks fills the block
  for (int d = 0; d < 3; ++d)
    counts[d] = static_cast<int>(std::floor((hi[d] - lo[d]) / spacing + 1e-9));
  const double lattice_rate = shear_mode_lattice_rate_1_s(lattice);
  const double face_bound = shear_mode_face_shift_bound(lattice, counts);
  std::vector<ShearWaveMetrics> metrics;
  for (const CoreSeries& s : series) {
    ShearWaveMetrics m;
    m.fitted_rate_1_s = -least_squares_slope(times, s.log_amplitude);
    m.first_step_rate_1_s = -std::expm1(s.log_amplitude[1] - s.log_amplitude[0]) / times[1];
    m.continuum_rate_1_s = nu * k * k;
    m.lattice_rate_1_s = lattice_rate;
    m.expected_rate_1_s = explicit_euler_decay_rate_1_s(lattice_rate, settings.time.step.dt_s);
    m.face_shift_bound = face_bound;
    m.final_amplitude_ratio = std::exp(s.log_amplitude.back() - s.log_amplitude.front());
    const double intercept_mean = [&] {
      double sum = 0;
      for (std::size_t n = 0; n < times.size(); ++n)
        sum += s.log_amplitude[n] + m.fitted_rate_1_s * times[n];
      return sum / static_cast<double>(times.size());
    }();
    for (std::size_t n = 0; n < times.size(); ++n)
      m.max_log_fit_residual = std::max(
          m.max_log_fit_residual,
          std::abs(s.log_amplitude[n] - (intercept_mean - m.fitted_rate_1_s * times[n])));
    m.max_core_displacement_over_r = s.max_displacement_m / settings.fluid.particle_radius_m;
    m.max_momentum_change_per_step = max_momentum_change;
    m.core_particles = static_cast<int>(s.ids.size());
    m.steps = simulation.step_count();
    m.time_s = times;
    m.log_amplitude = s.log_amplitude;
    metrics.push_back(m);
  }
  return metrics;
}

CaseResult run_viscous_shear_wave(const CaseOptions& options) {
  CaseResult r;
  r.name = "viscous_shear_wave";
  // 1.5 wavelengths from the x faces, where the free surface cannot carry the mode's shear stress
  // and the disturbance decays as exp(-k d); 3h from the stress-free y faces; h from the z faces.
  const ShearWaveCore core{30, 6, 2};
  const ShearWaveMetrics m = measure_viscous_shear_wave({}, {core})[0];
  // All terms of the mode's sum have one sign and only the pair gradients are single precision
  // (sph/pair_kernels.h), so the first step's rate is lambda to 2^-24 = 5.96e-8; the pressure
  // solves act in the core only at second order in U (1e-11 measured).
  r.near("first_step_rate_relative_error", m.first_step_rate_1_s / m.lattice_rate_1_s - 1, 0, 6e-8,
         "derivation: float pair gradients, 2^-24 relative on a sum of one sign");
  r.near("rate_relative_error", m.fitted_rate_1_s / m.expected_rate_1_s - 1, 0, m.face_shift_bound,
         "derivation: first-order bound of the faces' shift (lattice sum); lattice rate and "
         "explicit Euler exact (docs/validation.md#viscous_shear_wave)");
  r.at_most("max_momentum_change_per_step_over_sum_m_abs_v", m.max_momentum_change_per_step,
            1e-12, "derivation: antisymmetric pair forces (sph/forces.h); 1e-12 as case momentum");
  r.report("rate_over_nu_k2", m.fitted_rate_1_s / m.continuum_rate_1_s,
           "continuum nu k^2; the SPH lattice sum predicts expected_sph_rate_over_nu_k2");
  r.report("expected_sph_rate_over_nu_k2", m.expected_rate_1_s / m.continuum_rate_1_s,
           "lattice sum (h = 2 spacings) times explicit Euler's -ln(1 - lambda dt) / (lambda dt)");
  r.report("fitted_rate_1_s", m.fitted_rate_1_s, "-slope of ln A(t), least squares");
  r.report("expected_sph_rate_1_s", m.expected_rate_1_s, "shear_mode_lattice_rate.h");
  r.report("nu_k2_1_s", m.continuum_rate_1_s, "closed form");
  r.report("final_amplitude_ratio", m.final_amplitude_ratio, "A(T) / A(0)");
  r.report("max_log_fit_residual", m.max_log_fit_residual, "max |ln A - fitted line|");
  r.report("max_core_displacement_over_r", m.max_core_displacement_over_r,
           "the lattice of the derivation holds while << 1");
  r.report("core_particles", m.core_particles, "30 / 6 / 2 spacings inside the x / y / z faces");
  if (!options.report_dir.empty()) {
    std::string csv = "time_s,amplitude_over_initial,expected_sph\n";
    for (std::size_t n = 0; n < m.time_s.size(); ++n) {
      char line[96];
      std::snprintf(line, sizeof line, "%.6g,%.9g,%.9g\n", m.time_s[n],
                    std::exp(m.log_amplitude[n] - m.log_amplitude[0]),
                    std::exp(-m.expected_rate_1_s * m.time_s[n]));
      csv += line;
    }
    const std::string path = options.report_dir + "/viscous_shear_wave_amplitude.csv";
    io::write_file_atomically(path, csv);
    r.notes.push_back("plot data (t, A / A0, SPH expectation): " + path);
  }
  return r;
}

}  // namespace gsph::validation
