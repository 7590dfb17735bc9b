// Speed of the CPU tile rasteriser (render/rasterizer.h): ms per 800x800 frame and Gaussians per
// second for 100k and 1M Gaussians at SH degree 0 and 3, and for the shipped donut scene.
// Scene: Gaussians on a unit sphere (as a trained 3DGS object is surface-biased), flattened along
// the normal, sized so that neighbours overlap; seen from an orbit camera 3 m away.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "gaussian/spherical_harmonics.h"
#include "io/ply_convert.h"
#include "io/ply_reader.h"
#include "render/camera.h"
#include "render/projection.h"
#include "render/rasterizer.h"
#include "render/splat.h"

namespace {

using namespace gsph;

constexpr std::uint32_t kSeed = 20240601;
constexpr int kThreads = 2;

ParticleSet sphere_shell_scene(int count, int degree) {
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParticleSet scene;
  scene.sh_degree = degree;
  scene.resize(count);
  // Tangential std so that the count covers the sphere's area about twice: pi s^2 N = 2 * 4 pi.
  const double tangential = std::sqrt(8.0 / count);
  for (int i = 0; i < count; ++i) {
    const Vec3 normal_dir = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    scene.position_m[i] = normal_dir;
    const Mat3 flatten = (Mat3::Identity() - normal_dir * normal_dir.transpose()) * tangential * tangential +
                         normal_dir * normal_dir.transpose() * (0.1 * tangential) * (0.1 * tangential);
    scene.covariance_m2[i] = flatten * (0.5 + unit(rng));
    scene.opacity[i] = 0.2 + 0.8 * unit(rng);
    float* coeffs = scene.sh_coefficients.data() + std::size_t(i) * 3 * scene.sh_coefficients_per_channel();
    for (int k = 0; k < 3 * scene.sh_coefficients_per_channel(); ++k)
      coeffs[k] = float(k < 3 ? 2 * unit(rng) - 1 : 0.4 * unit(rng) - 0.2);
  }
  return scene;
}

render::Camera bench_camera() {
  render::OrbitCameraSettings orbit;
  orbit.radius_m = 3;
  orbit.fov_x_deg = 50;
  return render::orbit_camera(orbit, 0, 800, 800);
}

void report(benchmark::State& state, const ParticleSet& scene, const render::Camera& camera) {
  std::size_t entries = 0;  // (tile, Gaussian) pairs the rasteriser bins: narrowed footprints
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const render::ProjectedGaussian g =
        render::project_gaussian(camera, scene.position_m[i], scene.covariance_m2[i], scene.opacity[i]);
    if (!g.visible) continue;
    const render::SplatFootprint f = render::prepare_splat(g, Eigen::Vector3f::Ones()).footprint;
    if (!f.empty()) entries += std::size_t(f.x_end - f.x_begin) * (f.y_end - f.y_begin);
  }
  state.counters["gaussians_per_s"] =
      benchmark::Counter(double(scene.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["tile_entries_per_gaussian"] = double(entries) / scene.size();
  state.SetLabel("800x800, seed " + std::to_string(kSeed) + ", " + std::to_string(kThreads) + " threads");
}

void BM_RasterizeSphereShell(benchmark::State& state) {
  omp_set_num_threads(kThreads);
  const ParticleSet scene = sphere_shell_scene(int(state.range(0)), int(state.range(1)));
  const render::Camera camera = bench_camera();
  for (auto _ : state) benchmark::DoNotOptimize(render::rasterize(scene, camera, {}));
  report(state, scene, camera);
}
BENCHMARK(BM_RasterizeSphereShell)
    ->ArgsProduct({{100000, 1000000}, {0, 3}})
    ->ArgNames({"gaussians", "sh_degree"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_RasterizeDonut(benchmark::State& state) {
  omp_set_num_threads(kThreads);
  const std::string path = std::string(GSPH_SOURCE_DIR) + "/cases/scenes/gshairlod_donut_fused.ply";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("donut scene not found");
    return;
  }
  const ParticleSet scene = io::to_particle_set(io::read_ply(path).cloud);
  render::OrbitCameraSettings orbit;
  orbit.fov_x_deg = 39.6;
  orbit = render::fit_orbit_to_points(orbit, scene.position_m, 800, 800);
  const render::Camera camera = render::orbit_camera(orbit, 0, 800, 800);
  for (auto _ : state) benchmark::DoNotOptimize(render::rasterize(scene, camera, {}));
  report(state, scene, camera);
}
BENCHMARK(BM_RasterizeDonut)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
