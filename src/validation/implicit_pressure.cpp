#include "validation/implicit_pressure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/atomic_file.h"
#include "reference/direct_density_solve.h"
#include "reference/complementarity.h"
#include "reference/direct_solve.h"
#include "reference/independent_complementarity.h"
#include "reference/independent_system.h"
#include "sph/density_solve.h"
#include "sph/divergence_solve.h"
#include "sph/pressure_update.h"
#include "validation/density_solve_capture.h"
#include "validation/small_dam_break.h"

namespace gsph::validation {

namespace implicit_pressure_scenes {

sim::CaseSettings jittered_block(bool with_boundary_particles, sph::BoundaryPressure wall_pressure) {
  sim::CaseSettings s;
  s.fluid.particle_radius_m = 0.005;
  s.time.step.dt_s = 1e-3;
  s.boundary.model = with_boundary_particles ? sim::BoundaryModel::akinci2012 : sim::BoundaryModel::none;
  s.boundary.akinci2012.pressure = wall_pressure;
  s.boundary.box_min_m = Vec3::Zero();
  s.boundary.box_max_m = Vec3::Constant(0.07);
  sim::FluidBlockSettings block;
  block.max_m = Vec3::Constant(0.07);             // 7^3 = 343 particles
  block.position_jitter_m = 0.3 * 0.005;          // 0.3 r: irregular, never overlapping
  block.velocity_jitter_m_s = Vec3::Constant(0.1);  // a non-trivial right-hand side
  s.fluid_blocks = {block};
  s.solver.divergence.enabled = false;  // keep the captured v* = v + dt g (no extra solve)
  return s;
}

sim::CaseSettings hydrostatic_tank() {
  // A column like cases/hydrostatic.json at a smaller footprint (0.08 x 0.08 x 0.16 m, 1024
  // particles) with the published walls and nu = 1e-4; 0.6 s lets the column settle (the first
  // pressure wave has crossed the column many times: c ~ sqrt(g H) at least).
  sim::CaseSettings s;
  s.fluid.particle_radius_m = 0.005;
  s.fluid.kinematic_viscosity_m2_s = 1e-4;
  s.time.step.mode = sph::TimeStepMode::cfl;
  s.time.step.dt_s = 1e-3;
  s.time.step.max_dt_s = 4e-3;
  s.solver.density.max_density_error_percent = 0.01;
  s.solver.divergence.max_divergence_error_percent = 0.01;
  s.boundary.model = sim::BoundaryModel::akinci2012;
  s.boundary.box_min_m = Vec3::Zero();
  s.boundary.box_max_m = Vec3(0.08, 0.08, 0.2);
  sim::FluidBlockSettings block;
  block.max_m = Vec3(0.08, 0.08, 0.16);
  s.fluid_blocks = {block};
  s.time.end_time_s = 0.6;
  return s;
}

sim::CaseSettings dam_break() {
  // The small dam break; the frame at 0.15 s has a free surface and a front running along the
  // floor (clamped particles).
  sim::CaseSettings s = small_dam_break_case();
  s.time.end_time_s = 0.15;
  return s;
}

}  // namespace implicit_pressure_scenes

namespace {

using reference::Vector;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Converged DFSPH against the independent reference: 1e-6 for the iteration (check 3's limit
// against its own direct solve) and 1e-6 for the two codes' difference, the latter not derived
// (docs/validation.md#independent-reference).
constexpr double kConvergedAgreement = 2e-6;

struct OperatorCheck {
  double operator_difference = 0;  // max |A_mf e_k - A e_k| / max |A|
  double factor_difference = 0;    // max |factor_i + 1/A_ii| / factor_i
  double symmetric_form_difference = 0;  // max |D G + G^T G| / max |A| (uniform masses)
};

OperatorCheck check_operator(const ParticleSet& fluid, const sph::StepPairs& pairs,
                             const std::vector<double>& factor) {
  OperatorCheck c;
  const reference::SparseMatrix A = reference::assemble_density_system(fluid, pairs);
  const reference::Vector A_dense_max = Eigen::MatrixXd(A).cwiseAbs().colwise().maxCoeff();
  const double scale = A_dense_max.maxCoeff();
  const std::size_t n = fluid.size();
  std::vector<double> unit(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    unit[k] = 1.0;
    const Vector column = reference::apply_density_operator(fluid, pairs, unit);
    unit[k] = 0.0;
    c.operator_difference =
        std::max(c.operator_difference, (column - Vector(A.col(k))).cwiseAbs().maxCoeff() / scale);
  }
  if (!factor.empty())
    for (std::size_t i = 0; i < n; ++i)
      if (A.coeff(i, i) != 0)
        c.factor_difference = std::max(c.factor_difference,
                                       std::abs(factor[i] + 1.0 / A.coeff(i, i)) / factor[i]);
  if (reference::is_symmetric_system(fluid, pairs)) {
    const reference::SparseMatrix G = reference::assemble_pressure_acceleration(fluid, pairs);
    const reference::SparseMatrix sum = A + reference::SparseMatrix(G.transpose() * G);
    c.symmetric_form_difference = Eigen::MatrixXd(sum).cwiseAbs().maxCoeff() / scale;
  }
  return c;
}

struct IterativeRun {
  sph::SolveReport report;
  Vector q;
};

// DFSPH's density solve (the project's code, unchanged) from q = 0 (warm start off, so that the
// result depends only on the tolerance), on a copy of the captured inputs. It runs the projected
// update (sph/jacobi_update.h) with omega = 0.5: that iteration converges to the solution of the
// complementarity problem the direct solve answers, while the compression-only update (the
// default) never lowers a stiffness and stops at a point where over-pushed particles expand.
IterativeRun run_iterative(const CapturedDensitySolve& c, double tolerance_percent) {
  ParticleSet fluid = c.fluid;
  std::fill(fluid.kappa_density.begin(), fluid.kappa_density.end(), 0.0);
  sph::DensitySolveSettings settings;
  settings.update = sph::JacobiUpdate::projected;
  settings.relaxation = 0.5;  // below 2 / lambda_max(D^-1 A) = 2 / 2.8 (density_solve.h)
  settings.max_density_error_percent = tolerance_percent;
  settings.max_iterations = 10000000;  // "raised as far as needed": every run here converges
  settings.warm_start_factor = 0;
  sph::SolveScratch scratch;
  IterativeRun run;
  run.report = sph::solve_density(fluid, c.pairs(), c.factor, c.dt_s, c.rest_density_kg_m3,
                                  settings, scratch);
  run.q = Eigen::Map<const Vector>(fluid.kappa_density.data(), fluid.size());
  return run;
}

double relative_difference(const Vector& a, const Vector& b) { return (a - b).norm() / b.norm(); }

// The reference's wall term from the case's settings (mirrored: p_b = p_i, so q_i twice), not from
// the solver's pair tables, so that a wrong factor in the solver is seen.
double reference_wall_factor(const CapturedDensitySolve& c) { return c.mirrored_wall_pressure ? 2.0 : 1.0; }

// The reference's own active set: settled, and complementary to within 100 eps rho0 of round-off
// in the predicted error plus 1e-10 |e0| for the linear solve.
void check_reference_active_set(const std::string& key, const reference::IndependentComplementarity& solution,
                                const Vector& initial_error, double rho0, const std::string& system,
                                CaseResult& r) {
  r.at_least(key + ".active_set_stable", solution.stable && solution.factorized ? 1 : 0, 1,
             "the reference's own active-set loop (Eigen SparseLU) settles on the " + system +
                 " system (docs/validation.md#independent-reference)");
  r.at_most(key + ".complementarity_residual_kg_m3", solution.complementarity_residual_kg_m3,
            1e-10 * initial_error.norm() + 100 * kEps * rho0,
            "max |e_i| where q_i > 0 and max(e_i, 0) elsewhere: 1e-10 of |e0| for the linear solve plus "
            "100 eps rho0 of round-off");
}

// The error a DFSPH solve reports (stats.csv) against the reference's measure of the velocities it
// leaves, within the bound of the two codes' difference.
void check_reported_error(const std::string& name, const std::string& measure, double measured,
                          double reported, double margin_percent, CaseResult& r) {
  r.report(name + ".independent_average_" + measure + "_percent", measured,
           "the average " + measure + " its velocities leave, measured by the reference");
  r.at_most(name + ".reported_vs_independent_error_percent", std::abs(measured - reported), margin_percent,
            "the error the solver reports (stats.csv) against the reference's measure of its result: "
            "within the bound of the two codes' difference");
}

// The divergence system (BK17 Algorithm 2) on the same state, all of it from the reference: errors
// e_i = dt (D v)_i on particles with at least min_neighbors neighbours (zero elsewhere), the same
// matrix, its own active set. The default divergence solve from q = 0 is judged by the reference's
// measure of the velocities it leaves (docs/validation.md#independent-reference).
void compare_divergence_with_independent_reference(const std::string& key,
                                                   const CapturedDensitySolve& c, CaseResult& r) {
  const std::size_t n = c.fluid.size();
  const double rho0 = c.rest_density_kg_m3;
  const sph::DivergenceSolveSettings defaults;
  auto build = [&](std::span<const Vec3> velocity) {
    return reference::build_independent_system({c.fluid.position_m, velocity, c.fluid.mass_kg,
                                                c.boundary_position_m, rho0, c.support_radius_m,
                                                reference_wall_factor(c)});
  };
  const reference::IndependentSystem system = build(c.fluid.velocity_m_s);
  std::vector<char> eligible(n);
  for (std::size_t i = 0; i < n; ++i) eligible[i] = system.neighbour_count[i] >= defaults.min_neighbors;
  auto rate_error = [&](const reference::IndependentSystem& s) {
    Vector e(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) e[i] = eligible[i] ? c.dt_s * s.density_rate_kg_m3_s[i] : 0.0;
    return e;
  };
  const Vector e0 = rate_error(system);
  const reference::IndependentComplementarity solution =
      reference::solve_independent_complementarity(system.system.A, e0, c.dt_s, 1e-12 * rho0, &eligible);
  const std::string name = key + ".divergence";
  r.report(name + ".initial_error_percent", reference::average_compression_percent(e0, rho0),
           "average compressive dt Drho/Dt of the captured velocities, % of rho0");
  check_reference_active_set(name, solution, e0, rho0, "divergence", r);

  ParticleSet fluid = c.fluid;
  std::fill(fluid.kappa_divergence.begin(), fluid.kappa_divergence.end(), 0.0);
  sph::DivergenceSolveSettings settings;  // the default solve: 0.1 %, compression only
  settings.warm_start_factor = 0;
  sph::SolveScratch scratch;
  const sph::SolveReport report =
      sph::solve_divergence(fluid, c.pairs(), c.factor, c.dt_s, rho0, settings, scratch);
  const Vector q = Eigen::Map<const Vector>(fluid.kappa_divergence.data(), static_cast<Eigen::Index>(n));
  const reference::IndependentSystem after = build(fluid.velocity_m_s);
  const Vector e = rate_error(after);
  // Each term of the solver's rate carries its single-precision gradient (6e-8 relative): the
  // bound of the two codes' difference, as for the density system.
  double margin = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (eligible[i]) margin += 6e-8 * c.dt_s * after.density_rate_magnitude[i];
  const double margin_percent = 100 * margin / static_cast<double>(n) / rho0;
  const double measured = reference::average_compression_percent(e, rho0);
  const std::string solve = name + ".compression_only";
  r.report(solve + ".iterations", report.iterations, "DFSPH divergence solve from q = 0 at 0.1 %");
  r.report(solve + ".converged", report.converged ? 1 : 0, "within max_iterations (100, the default)");
  check_reported_error(solve, "divergence", measured, report.final_error_percent, margin_percent, r);
  r.report(solve + ".q_relative_difference", relative_difference(q, solution.q),
           "against the reference's complementarity solution (not expected to agree: the "
           "compression-only update never lowers a stiffness)");
}

// The independent reference (reference/independent_system.h): its own pairs, densities, rates,
// wall model and active-set loop (reference/independent_complementarity.h). Checked: its
// complementarity solution is exact; the converged DFSPH stiffness (projected update at 1e-10 %)
// is its solution; the error the default compression-only DFSPH solve (the one users run) reports
// is the one the reference measures on the velocities it leaves. Reported: the reference's q
// against the solver-assembled direct solve (when there is one) and against both DFSPH updates.
void compare_with_independent_reference(const std::string& scene, const CapturedDensitySolve& c,
                                        const Vector* direct_q, const Vector& converged_q, CaseResult& r) {
  const std::size_t n = c.fluid.size();
  const double rho0 = c.rest_density_kg_m3;
  auto independent_error = [&](std::span<const Vec3> velocity, reference::IndependentSystem* keep) {
    reference::IndependentSystem s = reference::build_independent_system(
        {c.fluid.position_m, velocity, c.fluid.mass_kg, c.boundary_position_m, rho0, c.support_radius_m,
         reference_wall_factor(c)});
    const Vector e = s.density_kg_m3 + c.dt_s * s.density_rate_kg_m3_s -
                     Vector::Constant(static_cast<Eigen::Index>(n), rho0);
    if (keep != nullptr) *keep = std::move(s);
    return e;
  };
  reference::IndependentSystem system;
  const Vector e0 = independent_error(c.fluid.velocity_m_s, &system);
  // Activation above the round-off of rho*: 1e-12 rho0, as solver.pressure = direct.
  const reference::IndependentComplementarity solution =
      reference::solve_independent_complementarity(system.system.A, e0, c.dt_s, 1e-12 * rho0);
  const std::string key = scene + ".independent";
  check_reference_active_set(key, solution, e0, rho0, "density", r);
  r.report(key + ".active_set_iterations", solution.solves, "factorisations, from the compressed particles");
  r.report(key + ".active_particles", static_cast<double>(solution.active_particles), "q > 0");
  if (direct_q != nullptr)
    r.report(key + ".q_vs_solver_direct_relative_difference", relative_difference(solution.q, *direct_q),
             "the same problem from the solver's pair tables (single-precision gradients) and its active set");
  r.at_most(key + ".q_vs_converged_dfsph_relative_difference", relative_difference(converged_q, solution.q),
            kConvergedAgreement,
            "the DFSPH projected update at 1e-10 % (the solver's code) against the reference's "
            "solution: the iteration's own 1e-6 (check 3) plus the two codes' difference "
            "(docs/validation.md#independent-reference)");

  // The default compression-only solve at the case's default tolerance, from q = 0.
  sph::DensitySolveSettings defaults;
  defaults.warm_start_factor = 0;
  for (const sph::JacobiUpdate update : {sph::JacobiUpdate::compression_only, sph::JacobiUpdate::projected}) {
    ParticleSet fluid = c.fluid;
    std::fill(fluid.kappa_density.begin(), fluid.kappa_density.end(), 0.0);
    sph::DensitySolveSettings settings = defaults;
    settings.update = update;
    if (update == sph::JacobiUpdate::projected) settings.relaxation = 0.5;
    sph::SolveScratch scratch;
    const sph::SolveReport report =
        sph::solve_density(fluid, c.pairs(), c.factor, c.dt_s, rho0, settings, scratch);
    const Vector q = Eigen::Map<const Vector>(fluid.kappa_density.data(), static_cast<Eigen::Index>(n));
    const std::string name = key + (update == sph::JacobiUpdate::projected ? ".projected" : ".compression_only");
    r.report(name + ".iterations", report.iterations, "DFSPH density solve from q = 0 at 0.01 %");
    r.report(name + ".q_relative_difference", relative_difference(q, solution.q),
             "against the reference's complementarity solution");
    if (update != sph::JacobiUpdate::compression_only) continue;
    // Its velocities judged by the reference: the average compression it claims to have reached.
    // The reference's predicted error differs from the solver's by at most 6e-8 dt sum |terms| +
    // 1e-12 rho0 per particle (validation/reference/independent_system_test.cpp).
    reference::IndependentSystem after;
    const Vector e = independent_error(fluid.velocity_m_s, &after);
    double margin = 0;
    for (std::size_t i = 0; i < n; ++i) margin += 6e-8 * c.dt_s * after.density_rate_magnitude[i] + 1e-12 * rho0;
    const double margin_percent = 100 * margin / static_cast<double>(n) / rho0;
    const double measured = reference::average_compression_percent(e, rho0);
    r.report(name + ".converged", report.converged ? 1 : 0, "within max_iterations (100, the default)");
    check_reported_error(name, "compression", measured, report.final_error_percent, margin_percent, r);
  }
  compare_divergence_with_independent_reference(key, c, r);
}

// Cross-check 3 and 4 on one captured step; rows of the tolerance table go to `csv`.
void compare_on_scene(const std::string& scene, const CapturedDensitySolve& c, CaseResult& r,
                      std::string& csv) {
  const sph::StepPairs pairs = c.pairs();
  const double rho0 = c.rest_density_kg_m3;
  const std::size_t n = c.fluid.size();
  r.report(scene + ".particles", static_cast<double>(n), "captured step at t = " + std::to_string(c.time_s) + " s");

  // The active set of the converged DFSPH solve.
  const double tight_tolerance = 1e-10;
  const IterativeRun tight = run_iterative(c, tight_tolerance);
  std::vector<char> active(n);
  for (std::size_t i = 0; i < n; ++i) active[i] = tight.q[i] > 0;
  const std::size_t active_count = std::count(active.begin(), active.end(), 1);
  r.report(scene + ".active_particles", static_cast<double>(active_count), "q > 0 in the 1e-10 % DFSPH solve");

  const reference::DensitySystem system = reference::assemble_system(c.fluid, pairs);
  const Vector e0 = reference::predicted_density_error(c.fluid, pairs, c.dt_s, rho0);
  const Vector b = -e0 / (c.dt_s * c.dt_s);
  const reference::DirectSolveResult direct =
      reference::solve_on_active_set(system, b, active, reference::DirectFactorization::cholmod_llt);
  r.at_least(scene + ".direct_factorization_ok", direct.factorization_ok ? 1 : 0, 1,
             "CHOLMOD factors G_S^T G_S (SPD when every active particle has neighbours)");
  r.at_most(scene + ".direct_relative_residual", direct.relative_residual, 1e-10,
            "check 4 (docs/validation.md#implicit_pressure): |A_SS q_S - b_S| / |b_S| <= 1e-10");
  const reference::DirectSolveResult lu =
      reference::solve_on_active_set(system, b, active, reference::DirectFactorization::umfpack_lu);
  r.report(scene + ".umfpack_vs_cholmod_relative_difference", relative_difference(lu.q, direct.q),
           "the same system by LU on A_SS and Cholesky on G_S^T G_S");

  // The direct q put through the solver's own velocity update and density prediction: the
  // active particles reach rho* = rho0, the clamped ones stay uncompressed (complementarity).
  ParticleSet corrected = c.fluid;
  sph::apply_stiffness_to_velocities(corrected, pairs, {direct.q.data(), n}, c.dt_s);
  const Vector e = reference::predicted_density_error(corrected, pairs, c.dt_s, rho0);
  double active_error = 0, clamped_compression = 0, min_q = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (active[i]) {
      active_error = std::max(active_error, std::abs(e[i]));
      min_q = std::min(min_q, direct.q[i]);
    } else {
      clamped_compression = std::max(clamped_compression, e[i]);
    }
  }
  // |e_S| <= |dt^2 (A_SS q_S - b_S)| + round-off of rho + dt s (~ 100 eps rho0 over ~50 terms).
  const double residual_bound = 1e-10 * e0.norm() + 100 * kEps * rho0;
  r.at_most(scene + ".direct_max_active_density_error_kg_m3", active_error, residual_bound,
            "residual 1e-10 |e0| plus 100 eps rho0 of round-off in rho*");
  r.at_least(scene + ".direct_min_active_q", min_q, 0,
             "the DFSPH active set is the direct solution's set: q_S > 0");
  r.report(scene + ".direct_max_clamped_compression_percent", 100 * clamped_compression / rho0,
           "clamped particles stay uncompressed (<= round-off)");

  // The selectable solver's own active-set loop must find the same solution.
  ParticleSet looped = c.fluid;
  reference::DirectDensitySolveDetails details;
  const sph::SolveReport loop = reference::solve_density_direct(looped, pairs, c.dt_s, rho0, {}, &details);
  r.at_least(scene + ".active_set_loop_stable", details.active_set_stable ? 1 : 0, 1,
             "solver.pressure = direct: the active set stops changing");
  r.report(scene + ".active_set_loop_iterations", loop.iterations, "factorisations");
  r.report(scene + ".active_set_loop_vs_reference_relative_difference",
           relative_difference(Eigen::Map<const Vector>(looped.kappa_density.data(), n), direct.q),
           "active-set loop vs direct solve on the DFSPH set");

  compare_with_independent_reference(scene, c, &direct.q, tight.q, r);

  // The tolerance ladder.
  double previous = std::numeric_limits<double>::infinity();
  double worst_ratio = 0;
  char line[256];
  for (double tolerance : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const IterativeRun run = run_iterative(c, tolerance);
    const double error = relative_difference(run.q, direct.q);
    worst_ratio = std::max(worst_ratio, error / previous);
    previous = error;
    char key[64];
    std::snprintf(key, sizeof key, "%s.tol_%g", scene.c_str(), tolerance);
    r.report(std::string(key) + ".iterations", run.report.iterations, "DFSPH density solve from q = 0");
    r.report(std::string(key) + ".q_relative_error", error, "|q_DFSPH - q_direct| / |q_direct|");
    r.report(std::string(key) + ".density_error_percent", run.report.final_error_percent,
             "average compression at exit, % of rho0");
    std::snprintf(line, sizeof line, "%s,%g,%d,%.6e,%.6e\n", scene.c_str(), tolerance,
                  run.report.iterations, error, run.report.final_error_percent);
    csv += line;
  }
  r.at_most(scene + ".q_error_ratio_per_tolerance_step", worst_ratio, 1.0,
            "check 3 (docs/validation.md#implicit_pressure): the error of q falls monotonically "
            "with the tolerance");
  const double tight_error = relative_difference(tight.q, direct.q);
  std::snprintf(line, sizeof line, "%s,%g,%d,%.6e,%.6e\n", scene.c_str(), tight_tolerance,
                tight.report.iterations, tight_error, tight.report.final_error_percent);
  csv += line;
  r.report(scene + ".tol_1e-10.iterations", tight.report.iterations, "DFSPH density solve from q = 0");
  r.at_most(scene + ".tol_1e-10.q_relative_error", tight_error, 1e-6,
            "check 3 (docs/validation.md#implicit_pressure): converged DFSPH (1e-10 %) agrees with "
            "the direct solve to 1e-6");
}

}  // namespace

CaseResult run_implicit_pressure(const CaseOptions& options) {
  CaseResult r;
  r.name = "implicit_pressure";
  namespace scenes = implicit_pressure_scenes;
  // Operator identities: both sides add the same products in a different order, so they differ
  // by round-off: ~50 neighbours x 50 terms of each entry at eps each, far below 1e-12.
  // The third block has the mirrored wall pressure (boundary term 2 q_i): A = D G unsymmetric.
  using sph::BoundaryPressure;
  const std::pair<bool, BoundaryPressure> blocks[] = {{false, BoundaryPressure::own},
                                                      {true, BoundaryPressure::own},
                                                      {true, BoundaryPressure::mirrored_hydrostatic}};
  for (const auto& [boundary, wall_pressure] : blocks) {
    const CapturedDensitySolve c =
        capture_density_solve(scenes::jittered_block(boundary, wall_pressure), 0);
    const bool mirrored = wall_pressure == BoundaryPressure::mirrored_hydrostatic;
    const std::string key =
        !boundary ? "jittered_free" : (mirrored ? "jittered_akinci_mirrored" : "jittered_akinci");
    const OperatorCheck check = check_operator(c.fluid, c.pairs(), c.factor);
    r.at_most_round_off(key + ".operator_vs_assembled", check.operator_difference, 1e-12,
              "check 1 (docs/validation.md#implicit_pressure): matrix-free A e_k vs assembled A, "
              "relative to max |A|");
    r.at_most_round_off(key + ".factor_vs_minus_inverse_diagonal", check.factor_difference, 1e-12,
              "check 2 (docs/validation.md#implicit_pressure): DFSPH factor vs -1 / A_ii, relative");
    if (!mirrored)
      r.at_most_round_off(key + ".DG_vs_minus_GtG", check.symmetric_form_difference, 1e-12,
                "uniform masses: D = -G^T, so D G = -G^T G up to round-off");
    // Non-uniform masses (+-25 %, deterministic): A = D G is no longer symmetric, UMFPACK solves it.
    ParticleSet varied = c.fluid;
    for (std::size_t i = 0; i < varied.size(); ++i) varied.mass_kg[i] *= 1 + 0.25 * std::sin(1.7 * i);
    const OperatorCheck nonuniform = check_operator(varied, c.pairs(), {});
    r.at_most_round_off(key + ".nonuniform_mass.operator_vs_assembled", nonuniform.operator_difference, 1e-12,
              "check 1 (docs/validation.md#implicit_pressure) with masses varied by +-25 %");
    const reference::DensitySystem system = reference::assemble_system(varied, c.pairs());
    std::vector<char> all(varied.size(), 1);
    const Vector e0 = reference::predicted_density_error(varied, c.pairs(), c.dt_s, c.rest_density_kg_m3);
    const reference::DirectSolveResult lu = reference::solve_on_active_set(
        system, -e0 / (c.dt_s * c.dt_s), all, reference::DirectFactorization::umfpack_lu);
    r.at_most(key + ".nonuniform_mass.umfpack_relative_residual", lu.relative_residual, 1e-10,
              "check 4 (docs/validation.md#implicit_pressure) for the non-symmetric system");
    // The independent reference on each boundary model: none, the walls' own term, mirrored.
    compare_with_independent_reference(key, c, nullptr, run_iterative(c, 1e-10).q, r);
  }
  std::string csv = "scene,tolerance_percent,iterations,q_relative_error,density_error_percent\n";
  compare_on_scene("hydrostatic", capture_density_solve(scenes::hydrostatic_tank(),
                                                        scenes::hydrostatic_tank().time.end_time_s),
                   r, csv);
  compare_on_scene("dam_break", capture_density_solve(scenes::dam_break(),
                                                      scenes::dam_break().time.end_time_s),
                   r, csv);
  if (!options.report_dir.empty()) {
    write_metrics_csv(r, options.report_dir + "/implicit_pressure.csv");
    io::write_file_atomically(options.report_dir + "/implicit_pressure_tolerances.csv", csv);
    r.notes.push_back("tolerance table: " + options.report_dir + "/implicit_pressure_tolerances.csv");
  }
  return r;
}

}  // namespace gsph::validation
