// Wires the subcommands into CLI11 and dispatches to the one the user chose.
#pragma once
#include <CLI/CLI.hpp>

namespace gsph::app {

void register_commands(CLI::App& cli);
int run_selected(CLI::App& cli);

}  // namespace gsph::app
