// Pins the physics part of the case file (sim/case_settings.h): shipped cases load, the effective
// case round-trips, and bad input is refused with an InputError naming the file and the field.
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
  const nlohmann::json effective = io::write_settings(validation::load_shipped_case("dam_break"));
  const CaseSettings again = read_case(effective, "case.json");
  EXPECT_EQ(io::write_settings(again), effective);
}

// The physics reader knows only the physics sections: output and render are read above sim.
TEST(CaseSettings, OutputAndRenderAreNotPhysicsKeys) {
  EXPECT_NE(error_of({{"render", {{"enabled", true}}}}).find("allowed"), std::string::npos);
  EXPECT_NE(error_of({{"output", {{"frame_interval_s", 0.1}}}}).find("allowed"), std::string::npos);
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

}  // namespace
}  // namespace gsph::sim
