// Covariance update speed on a jittered lattice of spacing 2r with h = 4r. BM_ImplicitEuler... to
// BM_Cayley...: one update_covariances pass (velocity-gradient gather with the kernel evaluated
// again + step matrix + Sigma' = A Sigma A^T), for each integrator and gradient form.
// BM_SimulationStep*: the whole per-step update as the simulation's post-step hook runs it
// (advance_covariances: gradients from the step's pair table, implicit Euler, stretch limit, one
// pass), against the same work in separate passes (update_covariances, a copy of every Sigma,
// limit_covariance_stretch), at the 59k dam break's particle count and at 1M; "Stretched" starts
// every other Gaussian 3r x r x 0.5r, beyond the limit's bounds (about half of the default case's
// Gaussians are limited each step), the others r^2 I; "AtTheCaps" starts every Gaussian as the dam
// break holds most of them after 0.5 s: one thin axis at the floor, the top at the cap, the middle
// one in between, randomly oriented (the limit's closed-form path). Sigma is reset between
// iterations (untimed).
// Wall-clock rate (the passes are multithreaded). Label: fixed seed 7, threads = OMP default.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "core/covariance.h"
#include "gaussian/covariance_update.h"
#include "sph/pair_kernels.h"

namespace {

using namespace gsph;

struct Scene {
  ParticleSet particles;
  sph::Neighborhood neighbors;
  double h = 0;
};

Scene jittered_lattice(std::size_t n) {
  const double r = 0.005, spacing = 2 * r;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  Scene s;
  s.h = 4 * r;
  s.particles.resize(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1 * spacing, 0.1 * spacing);
  std::size_t i = 0;
  for (int a = 0; a < side && i < n; ++a)
    for (int b = 0; b < side && i < n; ++b)
      for (int c = 0; c < side && i < n; ++c, ++i) {
        s.particles.position_m[i] = Vec3(a, b, c) * spacing + Vec3(u(rng), u(rng), u(rng));
        s.particles.velocity_m_s[i] = Vec3(u(rng), u(rng), u(rng)) * 100.0;
        s.particles.mass_kg[i] = 1000 * spacing * spacing * spacing;
        s.particles.density_kg_m3[i] = 1000;
        s.particles.covariance_m2[i] = Mat3::Identity() * r * r;
      }
  sph::update_neighbors(s.neighbors, s.particles.position_m, nullptr, {}, s.h);
  return s;
}

void run(benchmark::State& state, gaussian::CovarianceIntegrator integrator,
         gaussian::VelocityGradientForm form) {
  Scene s = jittered_lattice(static_cast<std::size_t>(state.range(0)));
  const sph::Kernel kernel(sph::KernelType::cubic_spline, s.h);
  gaussian::CovarianceSettings settings;
  settings.integrator = integrator;
  settings.gradient.form = form;
  for (auto _ : state) {
    const auto report = gaussian::update_covariances(s.particles, s.neighbors, kernel, 1e-4, settings);
    benchmark::DoNotOptimize(report.updated);
  }
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.particles.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel("seed 7, threads " + std::to_string(omp_get_max_threads()));
}

void BM_ImplicitEulerPlain(benchmark::State& state) {
  run(state, gaussian::CovarianceIntegrator::implicit_euler, gaussian::VelocityGradientForm::plain);
}
void BM_ImplicitEulerCorrected(benchmark::State& state) {
  run(state, gaussian::CovarianceIntegrator::implicit_euler, gaussian::VelocityGradientForm::corrected);
}
void BM_ExponentialPlain(benchmark::State& state) {
  run(state, gaussian::CovarianceIntegrator::exponential, gaussian::VelocityGradientForm::plain);
}
void BM_CayleyPlain(benchmark::State& state) {
  run(state, gaussian::CovarianceIntegrator::cayley, gaussian::VelocityGradientForm::plain);
}

BENCHMARK(BM_ImplicitEulerPlain)->RangeMultiplier(8)->Range(1 << 12, 1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ImplicitEulerCorrected)->RangeMultiplier(8)->Range(1 << 12, 1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExponentialPlain)->RangeMultiplier(8)->Range(1 << 12, 1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CayleyPlain)->RangeMultiplier(8)->Range(1 << 12, 1 << 18)->Unit(benchmark::kMillisecond)->UseRealTime();

struct StepScene {
  Scene scene;
  sph::PairKernels pairs;
  std::vector<Mat3> initial_covariances;
};

enum class Start { spheres, stretched, at_the_caps };

StepScene step_scene(std::size_t n, Start start) {
  StepScene s{jittered_lattice(n), {}, {}};
  const double r = 0.25 * s.scene.h;
  const sph::Kernel kernel(sph::KernelType::cubic_spline, s.scene.h);
  sph::compute_pair_kernels(s.pairs, kernel, s.scene.particles.position_m, s.scene.particles.mass_kg, {},
                            s.scene.neighbors);
  if (start == Start::stretched)
    for (std::size_t i = 0; i < n; i += 2)
      s.scene.particles.covariance_m2[i] = covariance_from_scale_rotation(
          Vec3(3, 1, 0.5) * r, Eigen::Quaterniond(1, 0.1 * (i % 7), 0.2, 0.3));
  if (start == Start::at_the_caps) {
    // The default limit: largest std-dev 0.5 h, anisotropy 4.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> g;
    const double cap = 0.5 * s.scene.h;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
      s.scene.particles.covariance_m2[i] = covariance_from_scale_rotation(
          Vec3(cap / 4, cap * (0.3 + 0.6 * u(rng)), cap), q.normalized());
    }
  }
  s.initial_covariances = s.scene.particles.covariance_m2;
  return s;
}

void run_step(benchmark::State& state, bool fused, Start start) {
  StepScene s = step_scene(static_cast<std::size_t>(state.range(0)), start);
  ParticleSet& p = s.scene.particles;
  const sph::Kernel kernel(sph::KernelType::cubic_spline, s.scene.h);
  const gaussian::CovarianceSettings settings;
  std::vector<Mat3> before;
  std::size_t limited = 0;
  for (auto _ : state) {
    state.PauseTiming();
    p.covariance_m2 = s.initial_covariances;
    state.ResumeTiming();
    if (fused) {
      limited = gaussian::advance_covariances(p, s.scene.neighbors.fluid, s.pairs.fluid_grad_w, s.scene.h,
                                              1e-4, settings).stretch_limited;
    } else {
      before = p.covariance_m2;
      gaussian::update_covariances(p, s.scene.neighbors, kernel, 1e-4, settings);
      limited = gaussian::limit_covariance_stretch(p, before, s.scene.h, settings.stretch_limit);
    }
    benchmark::DoNotOptimize(limited);
  }
  state.counters["particle_updates_per_s"] = benchmark::Counter(
      static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["limited_fraction"] = static_cast<double>(limited) / static_cast<double>(p.size());
  state.SetLabel("seed 7, threads " + std::to_string(omp_get_max_threads()));
}

void BM_SimulationStepFused(benchmark::State& state) { run_step(state, true, Start::spheres); }
void BM_SimulationStepSeparatePasses(benchmark::State& state) { run_step(state, false, Start::spheres); }
void BM_SimulationStepFusedStretched(benchmark::State& state) { run_step(state, true, Start::stretched); }
void BM_SimulationStepSeparatePassesStretched(benchmark::State& state) {
  run_step(state, false, Start::stretched);
}
void BM_SimulationStepFusedAtTheCaps(benchmark::State& state) { run_step(state, true, Start::at_the_caps); }

// 59,319 = the particles of cases/bench/dam_break_59k.json.
#define GSPH_STEP_SIZES Arg(59319)->Arg(1 << 20)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_SimulationStepFused)->GSPH_STEP_SIZES;
BENCHMARK(BM_SimulationStepSeparatePasses)->GSPH_STEP_SIZES;
BENCHMARK(BM_SimulationStepFusedStretched)->GSPH_STEP_SIZES;
BENCHMARK(BM_SimulationStepSeparatePassesStretched)->GSPH_STEP_SIZES;
BENCHMARK(BM_SimulationStepFusedAtTheCaps)->GSPH_STEP_SIZES;

}  // namespace

BENCHMARK_MAIN();
