// The `gsph` command: run | fill | render | validate | info (docs/design.md#command-line).
// Exit codes: 0 ok, 1 a validation failed, 2 bad input or usage, 3 the simulation diverged,
// 130 interrupted (checkpoint written), 70 an internal error (a bug).
#include <CLI/CLI.hpp>
#include <iostream>
#include <new>

#include "app/commands.h"
#include "core/errors.h"
#include "io/hdf5_file.h"

int main(int argc, char** argv) {
  gsph::io::h5::skip_library_exit_cleanup();  // before any other HDF5 call (io/hdf5_file.h)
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
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (the input asks for more than this machine holds)" << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << std::endl;
    return 70;  // EX_SOFTWARE: a bug, not bad input
  }
}
