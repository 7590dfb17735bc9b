#include "app/run_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <optional>

#include "app/run_inputs.h"
#include "core/errors.h"
#include "core/memory_use.h"
#include "io/run_archive.h"
#include "output/archive_frame_sink.h"
#include "output/case_file.h"
#include "output/png_frame_sink.h"
#include "render/render_settings.h"
#include "output/run_checkpoint.h"
#include "output/vtk_frame_sink.h"
#include "sim/case_settings.h"
#include "sim/run_case.h"
#include "sim/scene_fluid.h"
#include "sim/simulation.h"

namespace gsph::app {

namespace {

std::string case_name_of(const std::string& case_file) {
  return std::filesystem::path(case_file).stem().string();
}

// The fluid of the case: its scene's Gaussians (read, prepared, filled) or its fluid blocks.
// `scene` receives what summary.json reports of the scene (sim::scene_summary). A radius from
// scene.particles_across goes into `settings` and the run's case file (`effective`).
sim::Simulation make_simulation(sim::CaseSettings& settings, const std::string& case_file,
                                nlohmann::json& effective, nlohmann::json& scene) {
  if (settings.scene.ply.empty()) return sim::Simulation(settings);
  sim::SceneReport report;
  ParticleSet fluid = sim::scene_fluid(settings, case_file, &report, [](const sim::SceneReport& r) {
    std::fputs(sim::describe_fill_extent(r).c_str(), stderr);  // before a fill that may take long
  });
  settings.fluid.particle_radius_m = report.fluid.particle_radius_m;
  effective["fluid"]["particle_radius_m"] = report.fluid.particle_radius_m;
  scene = sim::scene_summary(report);
  std::fputs(sim::describe_scene(report, settings.scene).c_str(), stderr);
  return sim::Simulation(settings, std::move(fluid));
}

// A case run on another scene (--set scene.ply=...) no longer describes its own scene: its
// description becomes what ran (the scene, the case file and every override).
void describe_replaced_scene(const RunCommandOptions& options, sim::CaseSettings& settings,
                             nlohmann::json& effective) {
  const auto sets_scene = [](const std::string& a) { return a.rfind("scene.ply=", 0) == 0; };
  if (std::none_of(options.overrides.begin(), options.overrides.end(), sets_scene)) return;
  std::string overrides;
  for (const std::string& a : options.overrides) overrides += (overrides.empty() ? "" : ", ") + a;
  settings.description = "The scene " + std::filesystem::path(settings.scene.ply).filename().string() +
                         " with the settings of " + options.case_file + " (whose description is of " +
                         "its own scene), overridden by --set " + overrides + ".";
  effective["description"] = settings.description;
}

// The render camera's transforms file (an input), resolved against the case file and loaded.
std::vector<std::string> check_camera(render::RenderSettings& render, const std::string& case_file,
                                      bool resume, nlohmann::json& effective) {
  render::CameraSettings& camera = render.camera;
  if (!render.enabled || camera.kind != render::CameraKind::nerf_synthetic) return {};
  if (camera.transforms_file.empty())
    throw InputError(case_file, "render.camera.transforms_file",
                     "a NeRF-Synthetic transforms_*.json (render.camera.kind = nerf_synthetic)", "none");
  // Stored resolved, as scene.ply, so that the run directory's case.json works from there.
  if (!resume) {
    camera.transforms_file =
        std::filesystem::absolute(sim::resolve_scene_path(camera.transforms_file, case_file)).string();
    effective["render"]["camera"]["transforms_file"] = camera.transforms_file;
  }
  require_input_file(camera.transforms_file, case_file, "render.camera.transforms_file");
  render::camera_for_frame(camera, render.width_px, render.height_px, 0, "");  // reads it
  return {camera.transforms_file};
}

}  // namespace

int run_run(const RunCommandOptions& options) {
  const bool resume = !options.resume_dir.empty();
  if (resume && !options.case_file.empty())
    throw InputError("gsph run", "--resume", "no case file (the run directory's case.json is used)",
                     options.case_file);
  if (resume && !options.overrides.empty())
    throw InputError("gsph run", "--set", "no overrides with --resume (the run continues unchanged)",
                     options.overrides.front());
  if (resume && options.overwrite)
    throw InputError("gsph run", "--overwrite", "no --overwrite with --resume (it continues the run)",
                     "both");
  if (!resume && options.case_file.empty())
    throw InputError("gsph run", "CASE", "a case file, or --resume DIR", "neither");
  const std::string case_file = resume ? options.resume_dir + "/case.json" : options.case_file;
  if (resume && !std::filesystem::exists(options.resume_dir + "/run.h5"))
    throw InputError(options.resume_dir, "--resume", "a run directory with run.h5", "no run.h5 there");
  require_input_file(case_file, "gsph run", resume ? "--resume" : "CASE");
  nlohmann::json effective;
  output::RunCase run_case = output::load_run_case(case_file, options.overrides, &effective);
  sim::CaseSettings& settings = run_case.physics;
  // Every input, then the run directory, before any expensive work (app/run_inputs.h).
  std::vector<std::string> inputs = check_camera(run_case.render, case_file, resume, effective);
  if (!settings.scene.ply.empty()) {
    // The run directory's case.json must work from there (for --resume): store the scene's path
    // resolved against the case file it was written in.
    if (!resume) {
      settings.scene.ply =
          std::filesystem::absolute(sim::resolve_scene_path(settings.scene.ply, case_file)).string();
      effective["scene"]["ply"] = settings.scene.ply;
    }
    require_scene_file(settings.scene.ply, case_file, "scene.ply");
    inputs.push_back(settings.scene.ply);
  }
  if (!resume) describe_replaced_scene(options, settings, effective);
  const std::string run_dir = resume ? options.resume_dir
                              : options.output_dir.empty() ? "runs/" + case_name_of(case_file)
                                                           : options.output_dir;
  if (!resume) inputs.push_back(case_file);
  const RunDirectoryUse use = resume             ? RunDirectoryUse::resume
                              : options.overwrite ? RunDirectoryUse::overwrite
                                                  : RunDirectoryUse::fresh;
  check_run_directory(run_dir, use, inputs);
  if (run_case.render.enabled && run_case.render.camera.kind == render::CameraKind::orbit &&
      run_case.render.camera.fit_orbit == render::OrbitFit::container) {
    const std::optional<gaussian::ContainerBox> box = sim::container_box(settings.boundary);
    GSPH_CHECK(box.has_value(), "fit_orbit = container needs a box (output::read_run_case checks it)");
    run_case.render.camera.orbit = output::orbit_fitted_to_box(run_case.render, box->min_m, box->max_m);
    run_case.render.camera.fit_orbit = render::OrbitFit::none;
  }

  sim::RunOptions run_options;
  sim::Simulation simulation = make_simulation(settings, case_file, effective, run_options.scene);
  if (use == RunDirectoryUse::overwrite) empty_run_directory(run_dir);
  // A resumed run names its VTK frames as the run it continues (the archive keeps the name).
  std::string case_name = case_name_of(case_file);
  if (resume) {
    case_name = io::read_archive_summary(run_dir + "/run.h5").case_name;
    if (case_name.empty()) case_name = case_name_of(options.resume_dir);  // an older archive
  }
  // The sinks in the order their files were always written: VTK, PNG, then the archive.
  output::VtkFrameSink vtk(case_name, settings.fluid.rest_density_kg_m3);
  output::ArchiveFrameSink archive(case_name);
  run_options.run_dir = run_dir;
  run_options.sinks = {&vtk};
  std::optional<output::PngFrameSink> png;
  if (run_case.render.enabled) {
    png.emplace(run_case.render, std::filesystem::path(case_file).parent_path().string());
    const sim::CaseSettings& simulated = simulation.settings();  // with the scene's r
    png->set_fidelity_fluid({.kernel = simulated.fluid.kernel,
                             .support_radius_m = simulation.kernel().support_radius_m(),
                             .rest_density_kg_m3 = simulated.fluid.rest_density_kg_m3},
                            simulated.fluid.particle_radius_m);
    run_options.sinks.push_back(&*png);
  }
  run_options.sinks.push_back(&archive);
  run_options.output = run_case.output;
  run_options.show_progress = !options.quiet;
  run_options.handle_interrupts = true;
  std::fprintf(stderr, "%s: %zu fluid particles, %zu boundary particles, %.0f MB in use -> %s%s\n",
               case_file.c_str(), simulation.fluid().size(),
               simulation.boundary() ? simulation.boundary()->size() : 0,
               static_cast<double>(resident_memory_bytes()) / 1e6, run_dir.c_str(),
               resume ? " (resumed)" : "");
  if (resume) run_options.resume = output::resume_from_archive(run_dir, simulation);
  const sim::RunRecord record = sim::run_simulation(simulation, effective, run_options);
  std::printf("%s\n", record.summary.dump(2).c_str());
  if (record.summary.value("status", "") == "interrupted") {
    std::fprintf(stderr, "interrupted: %s\n", record.summary.value("message", "").c_str());
    return kInterruptedExitCode;
  }
  return 0;
}

}  // namespace gsph::app
