#include "validation/case_result.h"
#include "validation/covariance_dynamic.h"
#include "validation/covariance_models.h"
#include "validation/covariance_rotation.h"
#include "validation/covariance_shear.h"
#include "validation/covariance_stretch.h"
#include "validation/filling_ablation.h"
#include "validation/filling_solid.h"
#include "validation/implicit_pressure.h"
#include "validation/convergence.h"
#include "validation/stopping_rule.h"
#include "validation/dam_break.h"
#include "validation/fidelity_sphere.h"
#include "validation/free_fall.h"
#include "validation/hydrostatic.h"
#include "validation/kernel_moments.h"
#include "validation/momentum.h"
#include "validation/refinement_cases.h"
#include "validation/thin_sheet.h"
#include "validation/viscous_shear_wave.h"

namespace gsph::validation {

const std::vector<CaseEntry>& all_cases() {
  static const std::vector<CaseEntry> cases = {
      {"kernel_moments", "continuum and lattice moments of the SPH kernels", run_kernel_moments},
      {"hydrostatic", "viscous column at rest: pressure, volume, decay to rest", run_hydrostatic},
      {"hydrostatic_ensemble", "the viscous column's end state over three perturbed starts",
       run_hydrostatic_ensemble},
      {"hydrostatic_water", "the column with water's viscosity (nu = 1e-6)", run_hydrostatic_water},
      {"hydrostatic_default_configuration",
       "the column with cases/default.json's boundary, viscosity, time step and solver",
       run_hydrostatic_default_configuration},
      {"hydrostatic_paper_configuration",
       "the column with cases/paper.json's AABB clamp, viscosity, fixed dt and solver",
       run_hydrostatic_paper_configuration},
      {"dam_break", "Martin & Moyce 1952 column collapse: front and residual height",
       run_dam_break},
      {"dam_break_default_configuration",
       "the dam break with cases/default.json's boundary, viscosity, time step and solver",
       run_dam_break_default_configuration},
      {"dam_break_paper_configuration",
       "the dam break with cases/paper.json's AABB clamp, viscosity, fixed dt and solver",
       run_dam_break_paper_configuration},
      {"thin_sheet_rest", "droplets, one- and two-layer sheets at rest on the floor: walls, not clamp",
       run_thin_sheet_rest},
      {"sheet_impact", "a thin slab dropped on the floor: clamp, energy, CFL after the fact",
       run_sheet_impact},
      {"thin_plate_default_configuration",
       "a thin plate through cases/default.json: clamp, energy, CFL after the fact",
       run_thin_plate_default_configuration},
      {"free_fall", "unconfined block under gravity: centre of mass, relative motion",
       run_free_fall},
      {"momentum", "random velocities, no gravity: linear momentum per step", run_momentum},
      {"viscous_shear_wave", "decay rate of a shear wave U cos(kz) against the SPH lattice rate",
       run_viscous_shear_wave},
      {"convergence", "per-iteration errors of both solves at step 120 (paper Fig. 4)",
       run_convergence},
      {"stopping_rule", "both solves rerun at 40 tolerances stop where their tolerance says",
       run_stopping_rule},
      {"implicit_pressure", "DFSPH density solve vs the assembled system solved by SuiteSparse",
       run_implicit_pressure},
      {"filling_solid", "internal filling of test shapes and the donut scene", run_filling_solid},
      {"filling_ablation", "no filling / paper / solid / solid+relaxation: density and jitter",
       run_filling_ablation},
      {"filling_relaxation", "the relaxed solid fill keeps the rest density in the bulk",
       run_filling_relaxation},
      {"covariance_shear", "Sigma under simple shear: exact integrators, SPH gradient bias",
       run_covariance_shear},
      {"covariance_rotation", "Sigma under rigid rotation: implicit Euler closed form, orders",
       run_covariance_rotation},
      {"covariance_stretch", "det Sigma under trace-free strain: second-order volume change",
       run_covariance_stretch},
      {"covariance_dynamic", "det Sigma / det Sigma0 after a small dam break, three integrators",
       run_covariance_dynamic},
      {"covariance_models", "relaxation (Oldroyd-B), Yu & Turk kernels and their blend: closed forms",
       run_covariance_models},
      {"fidelity_sphere", "a ball of particles at rest: SPH surface and rendered coverage between discs",
       run_fidelity_sphere},
      {"refinement_hydrostatic", "hydrostatic pressure error at 8-14 particles across: its order",
       run_refinement_hydrostatic, false},
      {"refinement_dam_break", "dam-break front and height errors at 15-30 across: their orders",
       run_refinement_dam_break, false},
      {"refinement_viscous", "shear-wave rate at 14-28 particles per wavelength: its order",
       run_refinement_viscous, false},
      {"refinement_covariance", "covariance integrators under time-step refinement: their orders",
       run_refinement_covariance, false},
  };
  return cases;
}

}  // namespace gsph::validation
