// `gsph fill IN.ply -o OUT.ply [--case FILE] [--set scene.filling.mode=...]`: the scene pipeline of
// `gsph run` alone (sim/scene_fluid.h). Reads a trained 3DGS scene, prepares, places, fills (and
// relaxes, if asked) it with the case's scene.* and fluid.* settings, and writes the SPH-ready set
// as a standard 3DGS .ply, seeds included. IN.ply stands in for scene.ply.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace gsph::app {

struct FillCommandOptions {
  std::string input_ply;
  std::string output_ply;
  std::string case_file;  // "" = the built-in defaults, and no container (nothing to place in)
  std::vector<std::string> overrides;
};

CLI::App* add_fill_command(CLI::App& cli, FillCommandOptions& options);

int run_fill(const FillCommandOptions& options);

}  // namespace gsph::app
