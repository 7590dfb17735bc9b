// The whole case file: the simulation's physics (sim/case_settings.h), the run's frame schedule
// ("output", sim/run_case.h) and the renderer's settings ("render", render/render_settings.h).
// Read here, above sim and render, so that neither of them reads the other's settings.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "render/render_settings.h"
#include "sim/case_settings.h"
#include "sim/run_case.h"

namespace gsph::output {

struct RunCase {
  sim::CaseSettings physics;
  sim::OutputSettings output;     // when frames are taken and what the run records
  render::RenderSettings render;  // PNG frames of the Gaussians during the run
};

// The case file's keys in their order: "output" after "fluid_blocks", "render" last.
template <class V>
void visit_fields(V& v, RunCase& c) {
  sim::visit_fields(v, c.physics, [&](V& w) { w.section("output", c.output); });
  v.section("render", c.render);
}

// Reads a case from JSON (InputError naming `file` and the key on any problem) and checks the
// relations a single field cannot (sim::check_case, the render camera).
RunCase read_run_case(const nlohmann::json& root, const std::string& file);

// parse_json_file + every `--set key.path=value` + read_run_case. `effective` (if given) receives
// the JSON of the settings actually used (defaults filled in), for the run directory's case.json.
RunCase load_run_case(const std::string& path, const std::vector<std::string>& overrides,
                      nlohmann::json* effective = nullptr);

}  // namespace gsph::output
