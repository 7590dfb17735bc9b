// The physics of a case file: every setting of one simulation, as plain structs whose
// visit_fields functions list the JSON keys once (reader, writer of the effective case.json and
// --set overrides). A new section is one member of CaseSettings plus one v.section(...) line in
// its visit_fields. The case file's other sections (output, render) belong to the layers above
// sim; output/case_file.h reads the whole file.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/settings_fields.h"
#include "core/types.h"
#include "gaussian/covariance_update.h"
#include "reference/direct_density_solve.h"
#include "sim/divergence_guard.h"
#include "sim/scene_fluid.h"
#include "sph/boundary.h"
#include "sph/density_solve.h"
#include "sph/divergence_solve.h"
#include "sph/kernels.h"
#include "sph/time_step.h"

namespace gsph::sim {

struct FluidSettings {
  double particle_radius_m = 0.005;        // the paper's r
  double rest_density_kg_m3 = 1000;        // water (docs/design.md#units)
  double kinematic_viscosity_m2_s = 1e-6;  // water at 20 C
  sph::KernelType kernel = sph::KernelType::cubic_spline;  // SPlisHSPlasH's default kernel
  double support_radius_factor = 4;        // h = 4 r (SPlisHSPlasH, docs/design.md#lattice)
  double xsph_factor = 0;                  // XSPH epsilon; 0 = off
  // Particle volume V = factor (2r)^3, mass rho0 V. At 1 a lattice of spacing 2r starts at rho0.
  // SPlisHSPlasH uses 0.8 (FluidModel.cpp): its block then starts at 0.8 rho0 and holds 0.8 of
  // the water; the bench cases set it to compare with that code (docs/findings/performance.md).
  double particle_volume_factor = 1;
};

template <class V>
void visit_fields(V& v, FluidSettings& s) {
  v.number("particle_radius_m", s.particle_radius_m, Range::positive(), "m; lattice spacing 2r");
  v.number("rest_density_kg_m3", s.rest_density_kg_m3, Range::positive(), "kg/m^3");
  v.number("kinematic_viscosity_m2_s", s.kinematic_viscosity_m2_s, Range::non_negative(), "m^2/s");
  v.choice("kernel", s.kernel, sph::kKernelNames, "SPH kernel");
  v.number("support_radius_factor", s.support_radius_factor, Range::closed(2, 8), "h / r");
  v.number("xsph_factor", s.xsph_factor, Range::closed(0, 1), "XSPH epsilon");
  v.number("particle_volume_factor", s.particle_volume_factor, Range::open_closed(0, 1),
           "particle volume / (2r)^3");
}

// A box of fluid filled with a cubic lattice of spacing 2r, the first particle r inside the min
// corner (so a box of n spacings holds n particles per axis), moving with `velocity_m_s`.
struct FluidBlockSettings {
  Vec3 min_m = Vec3::Zero();
  Vec3 max_m = Vec3::Constant(0.1);
  Vec3 velocity_m_s = Vec3::Zero();
  double position_jitter_m = 0;  // uniform per-coordinate jitter in [-j, j]; 0 = exact lattice
  Vec3 velocity_jitter_m_s = Vec3::Zero();  // uniform per-component jitter in [-j_d, j_d]
  int seed = 1;                   // of the jitter (std::mt19937)
};

template <class V>
void visit_fields(V& v, FluidBlockSettings& s) {
  v.vec3("min_m", s.min_m, Range::any(), "m");
  v.vec3("max_m", s.max_m, Range::any(), "m");
  v.vec3("velocity_m_s", s.velocity_m_s, Range::any(), "m/s");
  v.number("position_jitter_m", s.position_jitter_m, Range::non_negative(), "m");
  v.vec3("velocity_jitter_m_s", s.velocity_jitter_m_s, Range::non_negative(), "m/s");
  v.integer("seed", s.seed, Range::closed(0, 2147483647), "random seed of the jitter");
}

// The boundary's settings live next to the boundary (sph/boundary.h).
using sph::BoundaryModel;
using sph::BoundarySettings;
using sph::StaticBoxSettings;

struct TimeSettings {
  sph::TimeStepSettings step;  // its keys sit directly in "time" (mode, dt_s, cfl_factor, ...)
  double end_time_s = 1.0;
};

template <class V>
void visit_fields(V& v, TimeSettings& s) {
  visit_fields(v, s.step);
  v.number("end_time_s", s.end_time_s, Range::positive(), "s");
}

// How the constant-density step is solved: DFSPH's projected Jacobi iteration, or the SuiteSparse
// direct solve of the same system with an active-set loop (docs/validation.md#implicit_pressure;
// small scenes only).
enum class PressureSolver { iterative, direct };

struct SolverSettings {
  sph::DivergenceSolveSettings divergence;
  sph::DensitySolveSettings density;
  PressureSolver pressure = PressureSolver::iterative;  // DFSPH (BK17 Algorithm 3)
  reference::DirectDensitySolveSettings direct;         // used when pressure = "direct"
};

template <class V>
void visit_fields(V& v, SolverSettings& s) {
  v.section("divergence", s.divergence);
  v.section("density", s.density);
  v.choice("pressure", s.pressure,
           {{"iterative", PressureSolver::iterative}, {"direct", PressureSolver::direct}},
           "iterative (DFSPH) | direct (SuiteSparse, active set; small scenes)");
  v.section("direct", s.direct);
}

struct CaseSettings {
  std::string description;  // what the case is and where it comes from (paper, derivation)
  FluidSettings fluid;
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);  // z up; 3DGS scenes may need another axis
  TimeSettings time;
  SolverSettings solver;
  BoundarySettings boundary;
  std::vector<FluidBlockSettings> fluid_blocks;
  GuardSettings guard;
  gaussian::CovarianceSettings covariance;  // Sigma from the SPH velocity gradient (the paper)
  SceneSettings scene;            // a 3DGS scene as the fluid (instead of fluid_blocks)
};

// `after_fluid_blocks(v)` visits the sections of the layers above that the case file lists
// there (the run's "output"), so that the case reference keeps its order.
template <class V, class Visit>
void visit_fields(V& v, CaseSettings& s, Visit&& after_fluid_blocks) {
  v.text("description", s.description, "what the case is and its source");
  v.section("fluid", s.fluid);
  v.vec3("gravity_m_s2", s.gravity_m_s2, Range::any(), "m/s^2");
  v.section("time", s.time);
  v.section("solver", s.solver);
  v.section("boundary", s.boundary);
  v.list("fluid_blocks", s.fluid_blocks);
  after_fluid_blocks(v);
  v.section("guard", s.guard);
  v.section("covariance", s.covariance);
  v.section("scene", s.scene);
}

template <class V>
void visit_fields(V& v, CaseSettings& s) {
  visit_fields(v, s, [](V&) {});
}

// Reads the physics sections from JSON (InputError naming `file` and the key on any problem; a
// whole case file is read by output/case_file.h) and checks them with check_case.
CaseSettings read_case(const nlohmann::json& root, const std::string& file);
// The relations a single field cannot check (min < max, blocks inside the container, ...).
void check_case(const CaseSettings& settings, const std::string& file);

// The support radius h = support_radius_factor * r and the particle mass
// particle_volume_factor * rho0 (2r)^3 (gaussian::LatticeFluid, via sim::lattice_fluid).
double support_radius_m(const FluidSettings& fluid);
double particle_mass_kg(const FluidSettings& fluid);

}  // namespace gsph::sim
