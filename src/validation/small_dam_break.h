// The project's small dam break (cases/small_dam_break.json) built in code for the validation cases
// that drive something with it: a 0.1 x 0.05 x 0.2 m column in a 0.3 x 0.05 x 0.25 m box with
// Akinci 2012 walls, r = 5 mm (1000 particles), CFL time step (max 2 ms). Callers set the end time.
#pragma once
#include "sim/case_settings.h"

namespace gsph::validation {

sim::CaseSettings small_dam_break_case();

}  // namespace gsph::validation
