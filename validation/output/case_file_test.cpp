// Pins output/case_file.h: the whole case file (physics, output, render) reads with its keys as
// they were, --set reaches every section, and the case reference lists the keys in their order.
#include "output/case_file.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/errors.h"
#include "io/case_reader.h"
#include "validation/case_files.h"

namespace gsph::output {
namespace {

std::string error_of(const nlohmann::json& root) {
  try {
    read_run_case(root, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseFile, EverySectionReadsAndTheEffectiveCaseRoundTrips) {
  nlohmann::json effective;
  const RunCase c = load_run_case(validation::case_file_path("default"),
                                  {"render.width_px=320", "output.frame_interval_steps=7", "time.end_time_s=0.05"},
                                  &effective);
  EXPECT_EQ(c.render.width_px, 320);
  EXPECT_EQ(c.output.frame_interval_steps, 7);
  EXPECT_EQ(c.physics.time.end_time_s, 0.05);
  EXPECT_EQ(effective["render"]["width_px"], 320);
  EXPECT_EQ(effective["output"]["frame_interval_steps"], 7);
  EXPECT_EQ(io::write_settings(read_run_case(effective, "case.json")), effective);
}

// `gsph info --case-reference` lists "output" after "fluid_blocks" and "render" last, as the case
// file always had them.
TEST(CaseFile, CaseReferenceKeepsTheKeyOrder) {
  RunCase defaults;
  io::FieldDescriber describer;
  visit_fields(describer, defaults);
  std::vector<std::string> sections;
  for (const auto& row : describer.rows()) {
    const std::string section = row.key.substr(0, row.key.find_first_of(".["));
    if (sections.empty() || sections.back() != section) sections.push_back(section);
  }
  const std::vector<std::string> expected = {"description", "fluid", "gravity_m_s2", "time", "solver",
                                             "boundary", "fluid_blocks", "output", "guard",
                                             "covariance", "scene", "render"};
  EXPECT_EQ(sections, expected);
}

// A zero up vector has no direction to normalise: the orbit camera would render a blank frame.
TEST(CaseFile, ZeroOrbitUpIsAnInputError) {
  auto with_up = [](double x, double y, double z) {
    return nlohmann::json{{"render", {{"camera", {{"orbit", {{"up", {x, y, z}}}}}}}}};
  };
  const std::string zero = error_of(with_up(0, 0, 0));
  EXPECT_NE(zero.find("test.json: \"render.camera.orbit.up\": expected a non-zero vector"),
            std::string::npos) << zero;
  EXPECT_NE(error_of(with_up(1e-200, 0, 0)).find("render.camera.orbit.up"), std::string::npos);
  EXPECT_EQ(error_of(with_up(0, 0.5, 0)), "");
}

TEST(CaseFile, PhysicsChecksStillApply) {
  EXPECT_NE(error_of({{"fluid", {{"particle_radius_m", -1}}}}).find("fluid.particle_radius_m"),
            std::string::npos);
  EXPECT_NE(error_of({{"time", {{"min_dt_s", 1}, {"max_dt_s", 0.1}}}}).find("time.min_dt_s"),
            std::string::npos);
  EXPECT_NE(error_of({{"rendr", {}}}).find("allowed"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("JSON object"), std::string::npos);
}

}  // namespace
}  // namespace gsph::output
