// Where the validation cases find the shipped case files (cases/*.json) and how they load one with
// overrides, so that `gsph run cases/X.json` and `gsph validate X` run the same setup.
#pragma once
#include <string>
#include <vector>

#include "sim/case_settings.h"

namespace gsph::validation {

// cases/<name>.json in the source tree.
std::string case_file_path(const std::string& name);

// The physics of output::load_run_case(case_file_path(name), overrides).
sim::CaseSettings load_shipped_case(const std::string& name,
                                    const std::vector<std::string>& overrides = {});

// "key=value" with every digit of the value: a --set override of a computed radius or step.
std::string exact_assignment(const std::string& key, double value);

// `geometry` (its box, fluid blocks, particle radius, gravity, end time and output) run with the
// physics and solver configuration of cases/<configuration>.json (fluid, time step, solver,
// boundary model and options, guard): e.g. "default", what a user runs by default, or "paper",
// the paper's own setting, validated on an analytic case (docs/validation.md#default_configuration).
sim::CaseSettings with_configuration_of(const std::string& configuration, sim::CaseSettings geometry);

// The kinetic energy sum 1/2 m v^2 in index order (J).
double kinetic_energy_j(const ParticleSet& particles);

}  // namespace gsph::validation
