#include "sim/scene_fluid.h"

#include <filesystem>

#include "io/ply_convert.h"
#include "io/ply_reader.h"
#include "sim/case_settings.h"

namespace gsph::sim {

std::string resolve_scene_path(const std::string& ply, const std::string& case_file) {
  const std::filesystem::path path(ply);
  if (path.is_absolute() || case_file.empty()) return ply;
  return (std::filesystem::path(case_file).parent_path() / path).lexically_normal().string();
}

ParticleSet scene_fluid(const SceneSettings& scene, const FluidSettings& fluid,
                        const std::string& case_file, SceneReport* report) {
  SceneReport local;
  SceneReport& r = report != nullptr ? *report : local;
  r.ply_path = resolve_scene_path(scene.ply, case_file);
  const io::PlyReadResult read = io::read_ply(r.ply_path);
  r.gaussians_in_file = read.vertices_in_file;
  const ParticleSet prepared =
      gaussian::prepare_scene(io::to_particle_set(read.cloud), scene.prepare, &r.prepared);
  ParticleSet filled =
      gaussian::fill_scene(prepared, scene.filling, fluid.particle_radius_m, &r.filled);
  if (scene.relaxation.enabled) {
    const gaussian::RelaxationFluid relaxation_fluid{fluid.particle_radius_m, fluid.rest_density_kg_m3,
                                                     fluid.kernel, fluid.support_radius_factor};
    r.relaxed = gaussian::relax_particles(filled, scene.relaxation, relaxation_fluid);
  }
  for (Vec3& v : filled.velocity_m_s) v = scene.initial_velocity_m_s;
  return filled;
}

}  // namespace gsph::sim
