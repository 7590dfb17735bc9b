// Pins the case-file contract of sim/case_settings.h: shipped cases load, the effective case
// round-trips, and bad input is refused with an InputError naming the file and the field.
#include "sim/case_settings.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "io/case_reader.h"
#include "sim/initial_state.h"
#include "validation/case_files.h"

namespace gsph::sim {
namespace {

std::string error_of(const nlohmann::json& root) {
  try {
    read_case(root, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseSettings, ShippedCasesLoad) {
  for (const char* name : {"default", "dam_break", "hydrostatic", "free_fall", "momentum",
                           "convergence", "viscous_shear_wave", "paper"})
    EXPECT_NO_THROW(validation::load_shipped_case(name)) << name;
}

TEST(CaseSettings, EffectiveCaseRoundTrips) {
  nlohmann::json effective;
  const CaseSettings s = load_case(validation::case_file_path("dam_break"), {}, &effective);
  const CaseSettings again = read_case(effective, "case.json");
  EXPECT_EQ(io::write_settings(again), effective);
}

TEST(CaseSettings, UnknownKeyAndBadValuesAreInputErrors) {
  EXPECT_NE(error_of({{"solver", {{"density", {{"max_eror_percent", 1}}}}}}).find("allowed"),
            std::string::npos);
  EXPECT_NE(error_of({{"fluid", {{"particle_radius_m", -1}}}}).find("fluid.particle_radius_m"),
            std::string::npos);
  // A block outside the container.
  const nlohmann::json outside = {
      {"boundary", {{"model", "akinci2012"}, {"box_min_m", {0, 0, 0}}, {"box_max_m", {1, 1, 1}}}},
      {"fluid_blocks", {{{"min_m", {0.5, 0.5, 0.5}}, {"max_m", {1.5, 0.9, 0.9}}}}}};
  EXPECT_NE(error_of(outside).find("fluid_blocks[0]"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("JSON object"), std::string::npos);
}

// A zero up vector has no direction to normalise: the orbit camera would render a blank frame.
TEST(CaseSettings, ZeroOrbitUpIsAnInputError) {
  auto with_up = [](double x, double y, double z) {
    return nlohmann::json{{"render", {{"camera", {{"orbit", {{"up", {x, y, z}}}}}}}}};
  };
  const std::string zero = error_of(with_up(0, 0, 0));
  EXPECT_NE(zero.find("test.json: \"render.camera.orbit.up\": expected a non-zero vector"),
            std::string::npos) << zero;
  EXPECT_NE(error_of(with_up(1e-200, 0, 0)).find("render.camera.orbit.up"), std::string::npos);
  EXPECT_EQ(error_of(with_up(0, 0.5, 0)), "");
}

TEST(InitialState, BlockOfNSpacingsHoldsNParticlesPerAxisAtMassRho0Spacing3) {
  CaseSettings s;
  s.fluid.particle_radius_m = 0.005;
  s.fluid_blocks.push_back({Vec3::Zero(), Vec3(0.1, 0.05, 0.03), Vec3::Zero(), 0, Vec3::Zero(), 1});
  const ParticleSet p = make_fluid_blocks(s);
  EXPECT_EQ(p.size(), 10u * 5u * 3u);
  // rho0 (2r)^3 = 1000 * 1e-6 kg, exact to round-off of the cube.
  EXPECT_NEAR(p.mass_kg[0], 1e-3, 1e-15);
  EXPECT_NEAR(p.position_m[0].x(), 0.005, 1e-15);
}

}  // namespace
}  // namespace gsph::sim
