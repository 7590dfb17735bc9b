// The `gsph` command: run | fill | render | validate | info (design.md's command-line contract).
// Exit codes: 0 ok, 1 a validation failed, 2 bad input or usage, 3 the simulation diverged.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.h"
#include "core/errors.h"

int main(int argc, char** argv) {
  CLI::App cli{"Gaussian SPH Fluid: 3D Gaussian Splatting scenes simulated as a DFSPH fluid"};
  cli.require_subcommand(1);
  gsph::app::register_commands(cli);
  try {
    cli.parse(argc, argv);
    return gsph::app::run_selected(cli);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const gsph::InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  } catch (const gsph::DivergenceError& e) {
    std::cerr << "diverged: " << e.what() << std::endl;
    return 3;
  }
}
