// Speed of the SuiteSparse implicit-pressure reference (docs/validation.md#implicit_pressure):
// assembly of G and A = -G^T G, CHOLMOD supernodal factorisation of G^T G, and the triangular
// solves, for a jittered cube of fluid in an Akinci 2012 container (every particle active). Label:
// seed 1, OMP threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <Eigen/CholmodSupport>
#include <cmath>
#include <map>

#include "reference/direct_solve.h"
#include "sim/simulation.h"

namespace {

using namespace gsph;

// The first step's density-solve inputs for a cube of side^3 particles (r = 5 mm, jitter 0.1 r).
struct Scene {
  ParticleSet fluid;
  sph::Neighborhood neighbors;
  sph::PairKernels kernels;
  std::vector<double> boundary_mass_kg;
  double dt_s = 0;
  sph::StepPairs pairs() const { return {neighbors, kernels, boundary_mass_kg}; }
};

const Scene& scene(int particles) {
  static std::map<int, Scene> cache;
  auto found = cache.find(particles);
  if (found != cache.end()) return found->second;
  const int side = static_cast<int>(std::lround(std::cbrt(static_cast<double>(particles))));
  const double r = 0.005;
  sim::CaseSettings s;
  s.fluid.particle_radius_m = r;
  s.boundary.model = sim::BoundaryModel::akinci2012;
  s.boundary.box_max_m = Vec3::Constant(side * 2 * r);
  sim::FluidBlockSettings block;
  block.max_m = s.boundary.box_max_m;
  block.position_jitter_m = 0.1 * r;
  block.seed = 1;
  s.fluid_blocks = {block};
  sim::Simulation simulation(s);
  Scene& out = cache[particles];
  simulation.pre_density_solve_hooks.push_back([&](const sim::DensitySolveContext& c) {
    out.fluid = c.fluid;
    out.neighbors = c.pairs.neighbors;
    out.kernels = c.pairs.kernels;
    out.boundary_mass_kg.assign(c.pairs.boundary_mass_kg.begin(), c.pairs.boundary_mass_kg.end());
    out.dt_s = c.dt_s;
  });
  simulation.step();
  return out;
}

void label(benchmark::State& state, const Scene& s, const reference::SparseMatrix* normal) {
  state.counters["particles"] = static_cast<double>(s.fluid.size());
  if (normal != nullptr) state.counters["nnz_GtG"] = static_cast<double>(normal->nonZeros());
  state.counters["particles_per_s"] = benchmark::Counter(
      static_cast<double>(s.fluid.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel("seed 1, threads " + std::to_string(omp_get_max_threads()));
}

void BM_Assembly(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    reference::DensitySystem system = reference::assemble_system(s.fluid, s.pairs());
    benchmark::DoNotOptimize(system.A.valuePtr());
  }
  label(state, s, nullptr);
}

void BM_CholmodFactorization(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const reference::SparseMatrix G = reference::assemble_pressure_acceleration(s.fluid, s.pairs());
  const reference::SparseMatrix normal = G.transpose() * G;
  for (auto _ : state) {
    Eigen::CholmodSupernodalLLT<reference::SparseMatrix, Eigen::Lower> llt;
    llt.compute(normal);
    if (llt.info() != Eigen::Success) state.SkipWithError("CHOLMOD factorisation failed");
  }
  label(state, s, &normal);
}

void BM_CholmodSolve(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const reference::SparseMatrix G = reference::assemble_pressure_acceleration(s.fluid, s.pairs());
  const reference::SparseMatrix normal = G.transpose() * G;
  Eigen::CholmodSupernodalLLT<reference::SparseMatrix, Eigen::Lower> llt;
  llt.compute(normal);
  const reference::Vector b = reference::Vector::Ones(normal.rows());
  for (auto _ : state) {
    reference::Vector q = llt.solve(b);
    benchmark::DoNotOptimize(q.data());
  }
  label(state, s, &normal);
}

}  // namespace

BENCHMARK(BM_Assembly)->Arg(1000)->Arg(10648)->Arg(50653)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CholmodFactorization)->Arg(1000)->Arg(10648)->Arg(50653)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CholmodSolve)->Arg(1000)->Arg(10648)->Arg(50653)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
