// Neighbour search speed: grid build (counting sort) + CSR list construction, on a lattice of
// spacing 2r with h = 4r (~33 neighbours each, as in the solver) and on uniform random points of
// the same density. Label: fixed seed 42, threads = OMP default (2 on the reference machine).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "sph/neighborhood.h"

namespace {

using gsph::Vec3;

std::vector<Vec3> lattice(std::size_t n, double spacing) {
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  std::vector<Vec3> p;
  p.reserve(n);
  for (int a = 0; a < side && p.size() < n; ++a)
    for (int b = 0; b < side && p.size() < n; ++b)
      for (int c = 0; c < side && p.size() < n; ++c) p.push_back(Vec3(a, b, c) * spacing);
  return p;
}

std::vector<Vec3> random_cube(std::size_t n, double spacing) {
  const double side = std::cbrt(static_cast<double>(n)) * spacing;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, side);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = Vec3(u(rng), u(rng), u(rng));
  return p;
}

void run(benchmark::State& state, const std::vector<Vec3>& points, double h) {
  gsph::sph::Neighborhood nb;
  for (auto _ : state) {
    gsph::sph::update_neighbors(nb, points, nullptr, {}, h);
    benchmark::DoNotOptimize(nb.fluid.indices.data());
  }
  state.counters["particles_per_s"] =
      benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["neighbours_per_particle"] =
      static_cast<double>(nb.fluid.indices.size()) / points.size();
  state.SetLabel("seed 42, threads " + std::to_string(omp_get_max_threads()));
}

void BM_NeighborhoodLattice(benchmark::State& state) {
  const double r = 0.005;
  run(state, lattice(state.range(0), 2 * r), 4 * r);
}

void BM_NeighborhoodRandom(benchmark::State& state) {
  const double r = 0.005;
  run(state, random_cube(state.range(0), 2 * r), 4 * r);
}

BENCHMARK(BM_NeighborhoodLattice)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NeighborhoodRandom)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
