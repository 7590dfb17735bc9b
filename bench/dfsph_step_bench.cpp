// One full DFSPH step (neighbour search, densities and factors, both solves, forces, advection)
// of a dam break with Akinci boundary particles, at about 10k, 100k and 1M fluid particles, and of
// the reference implementation's dam break (cases/bench/dam_break_*.json) after 0.1 s of flow.
// Counters: particle_steps_per_s, iterations per step of both solves, bytes per fluid particle.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "output/case_file.h"
#include "sim/simulation.h"

namespace {

// Resident set size in bytes (Linux /proc/self/statm).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * 4096.0;
}

// A dam break block of n_target particles (cube root per axis, height 2x width) in a tank three
// columns long; r = 0.005 m, CFL step; the block is released and stepped 5 times before timing.
gsph::sim::CaseSettings dam_break_case(long n_target) {
  gsph::sim::CaseSettings s;
  const double r = 0.005, spacing = 2 * r;
  const long across = std::lround(std::cbrt(n_target / 2.0));
  const double a = across * spacing;
  s.fluid.particle_radius_m = r;
  s.fluid.kinematic_viscosity_m2_s = 1e-6;
  s.time.step.mode = gsph::sph::TimeStepMode::cfl;
  s.time.step.max_dt_s = 2e-3;
  s.boundary.model = gsph::sim::BoundaryModel::akinci2012;
  s.boundary.box_min_m = gsph::Vec3::Zero();
  s.boundary.box_max_m = gsph::Vec3(3 * a, a, 2.5 * a);
  s.fluid_blocks.push_back({gsph::Vec3::Zero(), gsph::Vec3(a, a, 2 * a), gsph::Vec3::Zero(), 0,
                            gsph::Vec3::Zero(), 1});
  return s;
}

// Times one simulation step per benchmark iteration and sets the counters every case reports;
// returns the fluid particle count.
double time_steps(benchmark::State& state, gsph::sim::Simulation& simulation) {
  double density_iterations = 0, divergence_iterations = 0;
  long steps = 0;
  for (auto _ : state) {
    const gsph::sim::StepStats& s = simulation.step();
    density_iterations += s.density.iterations;
    divergence_iterations += s.divergence.iterations;
    ++steps;
  }
  const double n = static_cast<double>(simulation.fluid().size());
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["density_iterations"] = density_iterations / steps;
  state.counters["divergence_iterations"] = divergence_iterations / steps;
  return n;
}

void BM_DfsphStep(benchmark::State& state) {
  const int threads = 2;
  omp_set_num_threads(threads);
  const double before = resident_bytes();
  gsph::sim::Simulation simulation(dam_break_case(state.range(0)));
  for (int k = 0; k < 5; ++k) simulation.step();
  const double memory = resident_bytes() - before;
  const double n = time_steps(state, simulation);
  state.counters["boundary_particles"] = static_cast<double>(simulation.boundary()->size());
  state.counters["bytes_per_particle"] = memory / n;
  state.SetLabel("dam break, Akinci walls, seed none (lattice), " + std::to_string(threads) + " threads");
}

// The performance scene at 7k / 59k / 118k particles (argument: particles per block axis, 19, 39
// or 49), stepped to t = 0.1 s (the block has started to collapse, warm-started solves) before
// timing, so that the figures are those of a running simulation rather than of the first steps.
void BM_ReferenceDamBreakStep(benchmark::State& state) {
  const int threads = 2;
  omp_set_num_threads(threads);
  const long across = state.range(0);
  const std::string name = across == 19 ? "dam_break_7k" : across == 39 ? "dam_break_59k" : "dam_break_118k";
  const gsph::sim::CaseSettings settings =
      gsph::output::load_run_case(std::string(GSPH_SOURCE_DIR) + "/cases/bench/" + name + ".json", {}).physics;
  gsph::sim::Simulation simulation(settings);
  while (simulation.time_s() < 0.1) simulation.step();
  time_steps(state, simulation);
  state.SetLabel(name + ", seed none (lattice), " + std::to_string(threads) + " threads");
}

}  // namespace

BENCHMARK(BM_ReferenceDamBreakStep)->Arg(19)->Arg(39)->Arg(49)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(10);

BENCHMARK(BM_DfsphStep)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(5);

BENCHMARK_MAIN();
