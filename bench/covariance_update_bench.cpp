// Covariance update speed: one update_covariances pass (velocity-gradient gather over the fluid
// lists + step matrix + Sigma' = A Sigma A^T) on a jittered lattice of spacing 2r with h = 4r, for
// each integrator and gradient form. Wall-clock rate (the pass is multithreaded). Label: fixed
// seed 7, threads = OMP default.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "gaussian/covariance_update.h"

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

}  // namespace

BENCHMARK_MAIN();
