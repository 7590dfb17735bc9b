// `gsph fill IN.ply -o OUT.ply [--set filling.x=...]`: the preparation and internal filling stage
// alone. Reads a trained 3DGS scene, prepares it (cull, turn, normalise), fills it (and relaxes it
// if asked) and writes the SPH-ready set as a standard 3DGS .ply, seeds included.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/settings_fields.h"
#include "gaussian/filling.h"
#include "gaussian/initial_relaxation.h"
#include "gaussian/prepare.h"

namespace gsph::app {

// The settings `--set` reaches: "particle_radius_m", "prepare.*", "filling.*", "relaxation.*".
struct FillCommandSettings {
  double particle_radius_m = 0.005;  // the paper's r (in the normalised scene)
  gaussian::PrepareSettings prepare;
  gaussian::FillingSettings filling;
  gaussian::RelaxationSettings relaxation;
};

template <class V>
void visit_fields(V& v, FillCommandSettings& s) {
  v.number("particle_radius_m", s.particle_radius_m, Range::positive(), "m; lattice spacing 2r");
  v.section("prepare", s.prepare);
  v.section("filling", s.filling);
  v.section("relaxation", s.relaxation);
}

struct FillCommandOptions {
  std::string input_ply;
  std::string output_ply;
  std::vector<std::string> overrides;
};

CLI::App* add_fill_command(CLI::App& cli, FillCommandOptions& options);

int run_fill(const FillCommandOptions& options);

}  // namespace gsph::app
