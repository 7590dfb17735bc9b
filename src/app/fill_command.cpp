#include "app/fill_command.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/errors.h"
#include "gaussian/sh_rotation.h"
#include "io/case_reader.h"
#include "io/ply_convert.h"
#include "io/ply_reader.h"

namespace gsph::app {

CLI::App* add_fill_command(CLI::App& cli, FillCommandOptions& o) {
  CLI::App* command =
      cli.add_subcommand("fill", "prepare and fill a 3DGS scene; write the SPH-ready set as .ply");
  command->add_option("input", o.input_ply, "3DGS .ply file")->required();
  command->add_option("-o,--output", o.output_ply, "output .ply (surface kept + seeds)")->required();
  command->add_option("--set", o.overrides,
                      "override a setting: key.path=value, e.g. filling.mode=paper, "
                      "particle_radius_m=0.01, prepare.rotation_angle_deg=90 (repeatable)");
  return command;
}

namespace {

// The output must be a new .ply: writing over the input would lose the trained scene, and a PLY
// under another extension would mislead whatever opens it.
void check_fill_output(const FillCommandOptions& options) {
  namespace fs = std::filesystem;
  std::string extension = fs::path(options.output_ply).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".ply") throw InputError("", "-o", "a .ply file", options.output_ply);
  std::error_code input_error, output_error, error;
  const fs::path input = fs::weakly_canonical(options.input_ply, input_error);
  const fs::path output = fs::weakly_canonical(options.output_ply, output_error);
  const bool same_path = !input_error && !output_error && input == output;
  const bool same_file = fs::exists(options.output_ply, error) &&
                         fs::equivalent(options.input_ply, options.output_ply, error);
  if (same_path || same_file)
    throw InputError("", "-o", "an output path other than the input", options.output_ply);
}

}  // namespace

int run_fill(const FillCommandOptions& options) {
  check_fill_output(options);
  FillCommandSettings settings;
  if (!options.overrides.empty()) {
    nlohmann::json json = io::write_settings(settings);
    for (const std::string& assignment : options.overrides) io::apply_override(json, assignment);
    io::read_settings(json, "--set", "", settings);
  }
  const io::PlyReadResult ply = io::read_ply(options.input_ply);
  gaussian::PrepareReport prepared;
  const ParticleSet scene =
      gaussian::prepare_scene(io::to_particle_set(ply.cloud), settings.prepare, &prepared);
  gaussian::FillReport filled;
  ParticleSet out =
      gaussian::fill_scene(scene, settings.filling, settings.particle_radius_m, &filled);
  std::fprintf(stderr,
               "%s: %zu Gaussians, %zu below opacity %.3g dropped, scale %.6g; filling %s: "
               "%zu surface kept, %zu seeded (r = %.4g m)\n",
               options.input_ply.c_str(), prepared.input_count, prepared.dropped_low_opacity,
               settings.prepare.min_opacity, prepared.scale,
               gaussian::fill_mode_name(settings.filling.mode), filled.surface_kept,
               filled.seeded, settings.particle_radius_m);
  if (settings.filling.mode == gaussian::FillMode::solid)
    std::fprintf(stderr,
                 "solid filling: %zu buried Gaussians replaced by seeds, exterior sealed at %.4g m "
                 "from the Gaussians\n",
                 filled.buried_dropped, filled.sealing_distance_m);
  if (settings.relaxation.enabled) {
    gaussian::RelaxationFluid fluid;
    fluid.particle_radius_m = settings.particle_radius_m;
    const gaussian::RelaxationReport relaxed =
        gaussian::relax_particles(out, settings.relaxation, fluid);
    std::fprintf(stderr,
                 "relaxation: %d steps, mean compression %.4g %% -> %.4g %%, max displacement "
                 "%.4g m\n",
                 relaxed.steps, relaxed.initial_compression_percent,
                 relaxed.final_compression_percent, relaxed.max_displacement_m);
  }
  // A .ply stores no deformation: the scene rotation prepare_scene put there goes into the SH.
  gaussian::bake_deformation_rotation_into_sh(out);
  io::write_particles_ply(options.output_ply, out);
  std::fprintf(stderr, "wrote %zu Gaussians to %s\n", out.size(), options.output_ply.c_str());
  return 0;
}

}  // namespace gsph::app
