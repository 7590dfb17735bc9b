// `gsph render`: reads a 3DGS .ply, places the camera (orbit fitted to the scene, or a
// NeRF-Synthetic training camera), rasterises on the CPU and writes an 8-bit PNG.
#include "app/render_command.h"

#include <chrono>
#include <cstdio>

#include "core/errors.h"
#include "io/case_reader.h"
#include "io/ply_convert.h"
#include "io/ply_reader.h"
#include "render/png_image.h"
#include "render/rasterizer.h"

namespace gsph::app {

CLI::App* add_render_command(CLI::App& cli, RenderCommandOptions& o) {
  render::RenderSettings& s = o.settings;
  render::OrbitCameraSettings& orbit = s.camera.orbit;
  CLI::App* command = cli.add_subcommand("render", "render a 3DGS .ply to a PNG (CPU rasteriser)");
  command->add_option("input", o.input_ply, "3DGS .ply file")->required();
  command->add_option("-o,--output", o.output_png, "output PNG")->required();
  command->add_option("--camera", o.camera_file,
                      "NeRF-Synthetic transforms_*.json (default: an orbit camera fitted to the scene)");
  command->add_option("--frame", o.camera_frame, "frame index in the --camera file")->capture_default_str();
  command->add_option("--azimuth", orbit.azimuth_deg, "orbit azimuth, deg (-90: front of a z-up scene)")
      ->capture_default_str();
  command->add_option("--elevation", orbit.elevation_deg, "orbit elevation, deg")->capture_default_str();
  command->add_option("--fov", orbit.fov_x_deg, "horizontal field of view, deg")->capture_default_str();
  command->add_option("--up", o.up, "world up axis X Y Z (default 0 0 1)")->expected(3);
  command->add_option("--centre", o.centre_m, "orbit centre X Y Z (default: scene box centre)")->expected(3);
  command->add_option("--radius", o.radius_m, "orbit radius, m (default: fit the scene)");
  command->add_option("--width", s.width_px, "image width, px")->capture_default_str();
  command->add_option("--height", s.height_px, "image height, px")->capture_default_str();
  command->add_option("--background", o.background, "background R G B in [0, 1] (default black)")
      ->expected(3);
  command->add_flag("--alpha", s.alpha_channel, "write RGBA (alpha = coverage)");
  command->add_option("--set", o.overrides,
                      "override a render setting: key.path=value, e.g. color_correction.mode=tint_gamma");
  return command;
}

int run_render(const RenderCommandOptions& options) {
  render::RenderSettings settings = options.settings;
  if (options.up.size() == 3) settings.camera.orbit.up = Vec3(options.up[0], options.up[1], options.up[2]);
  if (options.background.size() == 3)
    settings.background = Vec3(options.background[0], options.background[1], options.background[2]);
  for (int c = 0; c < 3; ++c)
    if (!(settings.background[c] >= 0 && settings.background[c] <= 1))
      throw InputError("", "--background", "three numbers in [0, 1]", std::to_string(settings.background[c]));
  if (!options.overrides.empty()) {
    nlohmann::json json = io::write_settings(settings);
    for (const std::string& assignment : options.overrides) io::apply_override(json, assignment);
    io::read_settings(json, "--set", "", settings);
  }
  io::PlyReadResult ply = io::read_ply(options.input_ply);
  const ParticleSet scene = io::to_particle_set(ply.cloud);
  if (!options.camera_file.empty()) {
    settings.camera.kind = render::CameraKind::nerf_synthetic;
    settings.camera.transforms_file = options.camera_file;
    settings.camera.transforms_frame = options.camera_frame;
  } else if (settings.camera.kind == render::CameraKind::orbit) {
    render::OrbitCameraSettings& orbit = settings.camera.orbit;
    if (!(orbit.up.norm() > 0)) throw InputError("", "--up", "a non-zero vector X Y Z", "0 0 0");
    orbit = render::fit_orbit_to_points(orbit, scene.position_m, settings.width_px, settings.height_px);
    if (options.centre_m.size() == 3) orbit.centre_m = Vec3(options.centre_m[0], options.centre_m[1], options.centre_m[2]);
    if (options.radius_m > 0) orbit.radius_m = options.radius_m;
  }
  const render::Camera camera =
      render::camera_for_frame(settings.camera, settings.width_px, settings.height_px, 0, "");
  const auto start = std::chrono::steady_clock::now();
  const render::Image image = render::rasterize(scene, camera, render::rasterize_settings(settings));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  render::write_png(options.output_png, image, settings.alpha_channel);
  double coverage = 0;
  for (float a : image.alpha) coverage += a;
  coverage /= double(image.alpha.size());
  const Vec3 eye = camera.position_m();
  std::fprintf(stderr, "%s: %zu Gaussians (SH degree %d), camera at (%.4g, %.4g, %.4g), %dx%d px in %.3f s, "
               "mean coverage %.3f -> %s\n",
               options.input_ply.c_str(), scene.size(), scene.sh_degree, eye.x(), eye.y(), eye.z(),
               image.width_px, image.height_px, seconds, coverage, options.output_png.c_str());
  return 0;
}

}  // namespace gsph::app
