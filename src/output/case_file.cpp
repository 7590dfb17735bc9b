#include "output/case_file.h"

#include "core/errors.h"
#include "io/case_reader.h"

namespace gsph::output {

RunCase read_run_case(const nlohmann::json& root, const std::string& file) {
  if (!root.is_object()) throw InputError(file, "", "a JSON object at the top level", root.dump());
  const nlohmann::json* camera = root.contains("render") && root["render"].is_object() &&
                                         root["render"].contains("camera")
                                     ? &root["render"]["camera"]
                                     : nullptr;
  if (camera != nullptr && camera->is_object() && camera->contains("fit_orbit_to_scene"))
    throw InputError(file, "render.camera.fit_orbit_to_scene",
                     "the key \"render.camera.fit_orbit\": \"first_frame\" (its old meaning) or "
                     "\"container\" (the whole run in view)",
                     camera->at("fit_orbit_to_scene").dump());
  RunCase c;
  io::read_settings(root, file, "", c);
  sim::check_case(c.physics, file);
  render::require_usable_camera(c.render.camera, file, "render.camera");
  if (c.render.camera.fit_orbit == render::OrbitFit::container &&
      c.physics.boundary.model == sph::BoundaryModel::none)
    throw InputError(file, "render.camera.fit_orbit",
                     "\"none\" or \"first_frame\" with boundary.model = \"none\" (no container "
                     "to fit the orbit to)",
                     "\"container\"");
  if (c.render.fidelity.enabled && !c.render.enabled)
    throw InputError(file, "render.fidelity.enabled",
                     "false unless render.enabled is true (fidelity.csv measures the PNG frames)", "true");
  return c;
}

RunCase load_run_case(const std::string& path, const std::vector<std::string>& overrides,
                      nlohmann::json* effective) {
  nlohmann::json root = io::parse_json_file(path);
  if (!root.is_object()) throw InputError(path, "", "a JSON object at the top level", root.dump());
  for (const std::string& assignment : overrides) io::apply_override(root, assignment);
  RunCase c = read_run_case(root, path);
  if (effective != nullptr) *effective = io::write_settings(c);
  return c;
}

}  // namespace gsph::output
