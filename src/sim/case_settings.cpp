#include "sim/case_settings.h"

#include <sstream>

#include "core/errors.h"
#include "io/case_reader.h"

namespace gsph::sim {

namespace {

std::string format_vec3(const Vec3& x) {
  std::ostringstream out;
  out << "[" << x.x() << ", " << x.y() << ", " << x.z() << "]";
  return out.str();
}

void require_ordered_box(const std::string& file, const std::string& key, const Vec3& lo,
                         const Vec3& hi) {
  if ((lo.array() < hi.array()).all()) return;
  throw InputError(file, key, "min_m < max_m in every coordinate",
                   format_vec3(lo) + " .. " + format_vec3(hi));
}

void require_iteration_range(const std::string& file, const std::string& section,
                             const sph::JacobiSolveSettings& solve) {
  if (solve.min_iterations <= solve.max_iterations) return;
  throw InputError(file, section + ".min_iterations", "a value <= max_iterations",
                   std::to_string(solve.min_iterations));
}

}  // namespace

CaseSettings read_case(const nlohmann::json& root, const std::string& file) {
  if (!root.is_object()) throw InputError(file, "", "a JSON object at the top level", root.dump());
  CaseSettings s;
  io::read_settings(root, file, "", s);
  check_case(s, file);
  return s;
}

void check_case(const CaseSettings& s, const std::string& file) {
  const double r = s.fluid.particle_radius_m;
  for (std::size_t k = 0; k < s.fluid_blocks.size(); ++k) {
    const FluidBlockSettings& b = s.fluid_blocks[k];
    const std::string key = "fluid_blocks[" + std::to_string(k) + "]";
    require_ordered_box(file, key, b.min_m, b.max_m);
    if (((b.max_m - b.min_m).array() < 2 * r).any())
      throw InputError(file, key, "a box at least one spacing 2r = " + std::to_string(2 * r) +
                                      " m wide on every axis",
                       format_vec3(b.min_m) + " .. " + format_vec3(b.max_m));
  }
  if (s.boundary.model != BoundaryModel::none) {
    require_ordered_box(file, "boundary.box_min_m/box_max_m", s.boundary.box_min_m,
                        s.boundary.box_max_m);
    for (std::size_t k = 0; k < s.fluid_blocks.size(); ++k) {
      const FluidBlockSettings& b = s.fluid_blocks[k];
      const bool inside = (b.min_m.array() >= s.boundary.box_min_m.array()).all() &&
                          (b.max_m.array() <= s.boundary.box_max_m.array()).all();
      if (!inside)
        throw InputError(file, "fluid_blocks[" + std::to_string(k) + "]",
                         "a block inside the container " + format_vec3(s.boundary.box_min_m) +
                             " .. " + format_vec3(s.boundary.box_max_m),
                         format_vec3(b.min_m) + " .. " + format_vec3(b.max_m));
    }
  }
  for (std::size_t k = 0; k < s.boundary.static_boxes.size(); ++k) {
    const std::string key = "boundary.static_boxes[" + std::to_string(k) + "]";
    require_ordered_box(file, key, s.boundary.static_boxes[k].min_m, s.boundary.static_boxes[k].max_m);
    if (s.boundary.model != BoundaryModel::akinci2012)
      throw InputError(file, key, "static boxes only with boundary.model \"akinci2012\"",
                       "a static box with another model");
  }
  const sph::TimeStepSettings& t = s.time.step;
  if (t.min_dt_s > t.max_dt_s)
    throw InputError(file, "time.min_dt_s", "a value <= time.max_dt_s = " + std::to_string(t.max_dt_s),
                     std::to_string(t.min_dt_s));
  require_iteration_range(file, "solver.density", s.solver.density);
  require_iteration_range(file, "solver.divergence", s.solver.divergence);
}

double support_radius_m(const FluidSettings& fluid) {
  return lattice_fluid(fluid).support_radius_m();
}

double particle_mass_kg(const FluidSettings& fluid) {
  return fluid.particle_volume_factor * lattice_fluid(fluid).particle_mass_kg();
}

}  // namespace gsph::sim
