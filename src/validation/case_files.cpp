#include "validation/case_files.h"

#include <iomanip>
#include <sstream>

#include "output/case_file.h"

namespace gsph::validation {

std::string case_file_path(const std::string& name) {
  return std::string(GSPH_CASES_DIR) + "/" + name + ".json";
}

sim::CaseSettings load_shipped_case(const std::string& name,
                                    const std::vector<std::string>& overrides) {
  return output::load_run_case(case_file_path(name), overrides).physics;
}

std::string exact_assignment(const std::string& key, double value) {
  std::ostringstream out;
  out << key << '=' << std::setprecision(17) << value;
  return out.str();
}

double kinetic_energy_j(const ParticleSet& particles) {
  double sum = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    sum += 0.5 * particles.mass_kg[i] * particles.velocity_m_s[i].squaredNorm();
  return sum;
}

sim::CaseSettings with_configuration_of(const std::string& configuration_case,
                                        sim::CaseSettings geometry) {
  const sim::CaseSettings configuration = load_shipped_case(configuration_case);
  const double resolution_m = geometry.fluid.particle_radius_m;
  geometry.fluid = configuration.fluid;
  geometry.fluid.particle_radius_m = resolution_m;
  geometry.time.step = configuration.time.step;
  geometry.solver = configuration.solver;
  geometry.boundary.model = configuration.boundary.model;
  geometry.boundary.aabb = configuration.boundary.aabb;
  geometry.boundary.akinci2012 = configuration.boundary.akinci2012;
  geometry.guard = configuration.guard;
  return geometry;
}

}  // namespace gsph::validation
