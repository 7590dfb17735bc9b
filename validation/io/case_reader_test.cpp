// Pins the case-file contract: defaults kept for absent keys, and one clear error naming the file,
// the key path and the expected form for unknown keys, wrong types and out-of-range values.
#include "io/case_reader.h"

#include <gtest/gtest.h>

#include <fstream>

namespace gsph::io {
namespace {

enum class Flavour { plain, fancy };

struct Inner {
  double max_density_error_percent = 0.01;
  int max_iterations = 100;
};
template <class V>
void visit_fields(V& v, Inner& s) {
  v.number("max_density_error_percent", s.max_density_error_percent, Range::open_closed(0, 100), "%");
  v.integer("max_iterations", s.max_iterations, Range::closed(1, 10000), "");
}

struct Box {
  Vec3 min_m = Vec3::Zero();
};
template <class V>
void visit_fields(V& v, Box& s) {
  v.vec3("min_m", s.min_m, Range::any(), "m");
}

struct Outer {
  std::string description = "none";
  bool enabled = false;
  Flavour flavour = Flavour::plain;
  Inner solver;
  std::vector<Box> boxes;
};
template <class V>
void visit_fields(V& v, Outer& s) {
  v.text("description", s.description, "");
  v.boolean("enabled", s.enabled, "");
  v.choice("flavour", s.flavour, {{"plain", Flavour::plain}, {"fancy", Flavour::fancy}}, "");
  v.section("solver", s.solver);
  v.list("boxes", s.boxes);
}

std::string error_of(const std::string& text) {
  Outer o;
  try {
    read_settings(nlohmann::json::parse(text), "case.json", "", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseReader, AbsentKeysKeepDefaults) {
  Outer o;
  read_settings(nlohmann::json::parse(R"({"solver": {"max_iterations": 7}})"), "c.json", "", o);
  EXPECT_EQ(o.solver.max_iterations, 7);
  EXPECT_EQ(o.solver.max_density_error_percent, 0.01);
  EXPECT_EQ(o.description, "none");
}

TEST(CaseReader, ReadsEveryKind) {
  Outer o;
  read_settings(nlohmann::json::parse(
                    R"({"description":"d","enabled":true,"flavour":"fancy","boxes":[{"min_m":[1,2,3]}]})"),
                "c.json", "", o);
  EXPECT_EQ(o.description, "d");
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.flavour, Flavour::fancy);
  ASSERT_EQ(o.boxes.size(), 1u);
  EXPECT_EQ(o.boxes[0].min_m, Vec3(1, 2, 3));
}

TEST(CaseReader, OutOfRangeNamesFileKeyAndExpectation) {
  EXPECT_EQ(error_of(R"({"solver": {"max_density_error_percent": -1}})"),
            "case.json: \"solver.max_density_error_percent\": expected a number in (0, 100], got -1");
}

TEST(CaseReader, UnknownKeyListsAllowedKeys) {
  EXPECT_EQ(error_of(R"({"solver": {"max_eror_percent": 1}})"),
            "case.json: \"max_eror_percent\": unknown key in \"solver\"; allowed: "
            "max_density_error_percent, max_iterations");
}

TEST(CaseReader, WrongTypesAreErrors) {
  EXPECT_NE(error_of(R"({"enabled": 1})").find("\"enabled\": expected true or false"), std::string::npos);
  EXPECT_NE(error_of(R"({"solver": {"max_iterations": 2.5}})").find("expected an integer in [1, 10000]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"flavour": "odd"})").find("expected one of plain, fancy, got \"odd\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"solver": 3})").find("\"solver\": expected an object"), std::string::npos);
  EXPECT_NE(error_of(R"({"boxes": [{"min_m": [1, 2]}]})").find("\"boxes[0].min_m\": expected an array of 3"),
            std::string::npos);
}

TEST(CaseReader, WriterRoundTrips) {
  Outer o;
  o.solver.max_iterations = 42;
  o.flavour = Flavour::fancy;
  o.boxes = {Box{Vec3(1, 2, 3)}};
  Outer back;
  read_settings(write_settings(o), "written", "", back);
  EXPECT_EQ(back.solver.max_iterations, 42);
  EXPECT_EQ(back.flavour, Flavour::fancy);
  EXPECT_EQ(back.boxes[0].min_m, Vec3(1, 2, 3));
}

TEST(CaseReader, OverrideSetsNestedValues) {
  nlohmann::json root = nlohmann::json::parse(R"({"solver": {"max_iterations": 7}})");
  apply_override(root, "solver.max_iterations=9");
  apply_override(root, "flavour=fancy");
  apply_override(root, "boxes=[{\"min_m\":[0,0,1]}]");
  Outer o;
  read_settings(root, "c.json", "", o);
  EXPECT_EQ(o.solver.max_iterations, 9);
  EXPECT_EQ(o.flavour, Flavour::fancy);
  EXPECT_EQ(o.boxes[0].min_m, Vec3(0, 0, 1));
}

TEST(CaseReader, OverrideOfUnknownKeyFailsOnRead) {
  nlohmann::json root = nlohmann::json::object();
  apply_override(root, "solver.bogus=1");
  Outer o;
  EXPECT_THROW(read_settings(root, "c.json", "", o), InputError);
  EXPECT_THROW(apply_override(root, "novalue"), InputError);
}

}  // namespace
}  // namespace gsph::io

namespace gsph::io {
namespace {

TEST(CaseReader, NumberBeyondDoubleIsAnInputError) {
  // nlohmann::json reports 1e999 as out_of_range, not parse_error: both must become InputError.
  const std::string path = std::string(GSPH_BINARY_DIR) + "/case_overflow.json";
  std::ofstream(path) << R"({"inner": {"max_density_error_percent": 1e999}})";
  try {
    parse_json_file(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not valid JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
  }
  nlohmann::json root = nlohmann::json::object();
  try {
    apply_override(root, "inner.max_iterations=1e999");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inner.max_iterations"), std::string::npos) << e.what();
  }
}

TEST(CaseReader, DescriberListsEveryKeyWithDefaultAndRange) {
  Outer o;
  FieldDescriber describer;
  visit_fields(describer, o);
  std::vector<std::string> keys;
  for (const auto& row : describer.rows()) keys.push_back(row.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"description", "enabled", "flavour",
                                            "solver.max_density_error_percent",
                                            "solver.max_iterations", "boxes", "boxes[].min_m"}));
  const auto& tolerance = describer.rows()[3];
  EXPECT_EQ(tolerance.default_value, "0.01");
  EXPECT_EQ(tolerance.accepted, "(0, 100]");
  EXPECT_EQ(describer.rows()[2].accepted, "plain, fancy");
  EXPECT_NE(describe_as_markdown(describer.rows()).find("| `solver.max_iterations` | integer | `100` | [1, 10000] |"),
            std::string::npos);
}

}  // namespace
}  // namespace gsph::io
