// The direct divergence-free solve (reference/direct_divergence_solve.h), selected with
// solver.pressure = "direct": on a captured dam-break step it removes every compressive density
// rate (to its activation threshold), keeps q >= 0, and the iterative DFSPH divergence solve
// (projected update, converged to 1e-10 %) reaches the same q (docs/validation.md#implicit_pressure).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "reference/direct_divergence_solve.h"
#include "validation/density_solve_capture.h"
#include "validation/implicit_pressure.h"

namespace gsph::reference {
namespace {

TEST(DirectDivergenceSolve, RemovesCompressionAndMatchesTheConvergedIterativeSolve) {
  namespace scenes = validation::implicit_pressure_scenes;
  const validation::CapturedDensitySolve c =
      validation::capture_density_solve(scenes::dam_break(), scenes::dam_break().time.end_time_s);
  const sph::DivergenceSolveSettings defaults;
  ParticleSet direct = c.fluid;
  std::fill(direct.kappa_divergence.begin(), direct.kappa_divergence.end(), 0.0);
  const sph::SolveReport report =
      solve_divergence_direct(direct, c.pairs(), c.dt_s, c.rest_density_kg_m3, defaults.min_neighbors, {});
  EXPECT_TRUE(report.converged);
  EXPECT_GT(report.initial_error_percent, 1e-3);  // there was compression to remove
  // Each remaining compressive rate is below the activation threshold, 1e-10 % of rho0 per step.
  EXPECT_LE(report.final_error_percent, 1e-10);
  const Eigen::Map<const Vector> q(direct.kappa_divergence.data(), static_cast<Eigen::Index>(direct.size()));
  EXPECT_GE(q.minCoeff(), 0.0);
  EXPECT_GT(q.maxCoeff(), 0.0);

  ParticleSet iterative = c.fluid;
  std::fill(iterative.kappa_divergence.begin(), iterative.kappa_divergence.end(), 0.0);
  sph::DivergenceSolveSettings tight;
  tight.update = sph::JacobiUpdate::projected;
  tight.relaxation = 0.5;
  tight.warm_start_factor = 0;
  tight.max_divergence_error_percent = 1e-10;
  tight.max_iterations = 10000000;
  sph::SolveScratch scratch;
  const sph::SolveReport converged = sph::solve_divergence(iterative, c.pairs(), c.factor, c.dt_s,
                                                           c.rest_density_kg_m3, tight, scratch);
  ASSERT_TRUE(converged.converged);
  const Eigen::Map<const Vector> q_iterative(iterative.kappa_divergence.data(),
                                             static_cast<Eigen::Index>(iterative.size()));
  // As the density solve's check 3: converged DFSPH agrees with the direct solve to 1e-6.
  EXPECT_LE((q_iterative - q).norm() / q.norm(), 1e-6);
}

}  // namespace
}  // namespace gsph::reference
