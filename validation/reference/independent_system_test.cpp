// The independent reference (reference/independent_system.h) against the solver on a captured
// step of a jittered block in a box with Akinci walls: its own kernel, neighbours, boundary
// volumes, densities and assembly of the density system must agree with the solver's, each to the
// precision of the solver's storage; a solver bug in any of them shows as a difference here
// (docs/validation.md#independent-reference).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

#include "reference/complementarity.h"
#include "reference/density_system.h"
#include "reference/independent_complementarity.h"
#include "reference/independent_system.h"
#include "sph/kernels.h"
#include "validation/density_solve_capture.h"
#include "validation/implicit_pressure.h"

namespace gsph::reference {
namespace {

TEST(IndependentKernel, IsNormalisedAndMatchesTheSolversKernel) {
  const double h = 0.02;
  // Integral of W over R^3 by the midpoint rule in r: 1 to the quadrature's O(dr^2).
  const int steps = 20000;
  double integral = 0;
  for (int k = 0; k < steps; ++k) {
    const double r = (k + 0.5) * h / steps;
    integral += 4 * std::numbers::pi * r * r * cubic_spline_value(r, h) * h / steps;
  }
  EXPECT_NEAR(integral, 1.0, 1e-8);
  // dW/dr by central differences of the value.
  for (double r : {0.1 * h, 0.3 * h, 0.49 * h, 0.51 * h, 0.8 * h, 0.97 * h}) {
    const double dr = 1e-6 * h;
    const double derivative = (cubic_spline_value(r + dr, h) - cubic_spline_value(r - dr, h)) / (2 * dr);
    EXPECT_NEAR(cubic_spline_gradient_over_r(r, h) * r, derivative, 1e-6 * std::abs(derivative)) << r / h;
  }
  const sph::Kernel solver(sph::KernelType::cubic_spline, h);
  for (int k = 1; k < 100; ++k) {
    const double r = k * h / 100;
    EXPECT_NEAR(cubic_spline_value(r, h), solver.value(r), 1e-13 * solver.value(0)) << r / h;
    const Vec3 x(r, 0, 0);
    EXPECT_NEAR(cubic_spline_gradient_over_r(r, h) * r, solver.gradient(x)[0],
                1e-12 * std::abs(solver.gradient(x)[0]) + 1e-300) << r / h;
  }
}

struct Scene {
  validation::CapturedDensitySolve captured;
  IndependentSystem independent;
};

Scene block_in_a_box() {
  Scene s;
  s.captured = validation::capture_density_solve(validation::implicit_pressure_scenes::jittered_block(true), 0);
  const validation::CapturedDensitySolve& c = s.captured;
  s.independent = build_independent_system({c.fluid.position_m, c.fluid.velocity_m_s, c.fluid.mass_kg,
                                            c.boundary_position_m, c.rest_density_kg_m3, c.support_radius_m});
  return s;
}

// The reference's predicted error rho + dt D v* - rho0 of the captured state.
Vector predicted_error(const Scene& s) {
  const std::size_t n = s.captured.fluid.size();
  return s.independent.density_kg_m3 + s.captured.dt_s * s.independent.density_rate_kg_m3_s -
         Vector::Constant(static_cast<Eigen::Index>(n), s.captured.rest_density_kg_m3);
}

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

double max_abs(const SparseMatrix& m) { return Eigen::MatrixXd(m).cwiseAbs().maxCoeff(); }

TEST(IndependentSystem, AgreesWithTheSolverOnABlockInABox) {
  const Scene s = block_in_a_box();
  const validation::CapturedDensitySolve& c = s.captured;
  const IndependentSystem& r = s.independent;
  const std::size_t n = c.fluid.size();
  ASSERT_GT(c.boundary_position_m.size(), 0u);
  // Pairs: the same neighbour sets (a wrong search radius or a missed cell changes the count).
  EXPECT_EQ(r.fluid_pairs, c.neighbors.fluid.indices.size());
  // Boundary volumes, densities: double sums over the same pairs in another order.
  for (std::size_t b = 0; b < c.boundary_position_m.size(); ++b)
    ASSERT_NEAR(r.boundary_volume_m3[b] * c.rest_density_kg_m3, c.boundary_mass_kg[b],
                1e-12 * c.boundary_mass_kg[b]) << b;
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_NEAR(r.density_kg_m3[i], c.fluid.density_kg_m3[i], 1e-12 * c.rest_density_kg_m3) << i;
  // The system: the solver stores its fluid gradients in single precision (relative 6e-8 each,
  // sph/pair_kernels.h); A is a sum of products of two of them: 2.4e-7 of the largest term, which
  // is at most max|A| here (no cancellation in the diagonal that dominates).
  const SparseMatrix solver_A = assemble_density_system(c.fluid, c.pairs());
  const double a_difference = max_abs(SparseMatrix(r.system.A - solver_A)) / max_abs(solver_A);
  EXPECT_LE(a_difference, 2.4e-7);
  RecordProperty("system_difference_over_max", short_number(a_difference));
  // The predicted error rho + dt D v* - rho0 against the solver's: per particle within the
  // single-precision rounding of its fluid gradients, 6e-8 of dt sum_j |m_j v_ij . gradW_ij|, plus
  // the round-off of the density sums (1e-12 rho0).
  const Vector solver_error = predicted_density_error(c.fluid, c.pairs(), c.dt_s, c.rest_density_kg_m3);
  const Vector error = r.density_kg_m3 + c.dt_s * r.density_rate_kg_m3_s -
                       Vector::Constant(static_cast<Eigen::Index>(n), c.rest_density_kg_m3);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double bound = 6e-8 * c.dt_s * r.density_rate_magnitude[i] + 1e-12 * c.rest_density_kg_m3;
    EXPECT_LE(std::abs(error[i] - solver_error[i]), bound) << i;
    worst = std::max(worst, std::abs(error[i] - solver_error[i]) / bound);
  }
  RecordProperty("predicted_error_difference_over_bound", short_number(worst));
}

TEST(IndependentSystem, ComplementaritySolutionHasNoCompressionAndNoTension) {
  const Scene s = block_in_a_box();
  const validation::CapturedDensitySolve& c = s.captured;
  const std::size_t n = c.fluid.size();
  const Vector e0 = predicted_error(s);
  std::vector<char> start(n, 1);
  const ComplementaritySolution solution =
      solve_complementarity(s.independent.system, e0, c.dt_s, c.rest_density_kg_m3, start, {});
  EXPECT_TRUE(solution.stable);
  EXPECT_GT(solution.active_particles, 0u);
  EXPECT_LT(solution.active_particles, n);  // some particles stay uncompressed: the constraint acts
  EXPECT_GE(solution.q.minCoeff(), 0.0);
  // Exact up to the linear solve (relative residual <= 1e-10) and the round-off of rho*.
  EXPECT_LE(solution.complementarity_residual_kg_m3, 1e-10 * e0.norm() + 100 * 2.2e-16 * c.rest_density_kg_m3);
}

// The mirrored wall pressure: the reference's A (wall term twice in G, once in D) against the
// solver's assembly of the same block, within the single-precision bound of the test above.
TEST(IndependentSystem, AgreesWithTheSolverOnTheMirroredWallSystem) {
  const validation::CapturedDensitySolve c = validation::capture_density_solve(
      validation::implicit_pressure_scenes::jittered_block(true, sph::BoundaryPressure::mirrored_hydrostatic), 0);
  ASSERT_EQ(c.boundary_pressure_factor, 2);
  const IndependentInput input{c.fluid.position_m, c.fluid.velocity_m_s, c.fluid.mass_kg, c.boundary_position_m,
                               c.rest_density_kg_m3, c.support_radius_m, 2.0};
  const IndependentSystem mirrored = build_independent_system(input);
  const SparseMatrix solver_A = assemble_density_system(c.fluid, c.pairs());
  EXPECT_LE(max_abs(SparseMatrix(mirrored.system.A - solver_A)) / max_abs(solver_A), 2.4e-7);
  EXPECT_FALSE(mirrored.system.symmetric);
  // With the term once the system is another one (the walls push the first layer half as hard).
  IndependentInput own = input;
  own.boundary_pressure_factor = 1;
  const IndependentSystem once = build_independent_system(own);
  EXPECT_GT(max_abs(SparseMatrix(once.system.A - solver_A)) / max_abs(solver_A), 1e-3);
  // D does not carry the factor: the density rates are the same.
  EXPECT_EQ((once.density_rate_kg_m3_s - mirrored.density_rate_kg_m3_s).cwiseAbs().maxCoeff(), 0.0);
}

SparseMatrix dense_to_sparse(const Eigen::MatrixXd& m) { return m.sparseView(); }

// The reference's own active-set loop on 2 x 2 systems solved by hand (e = e0 + A q, dt = 1).
TEST(IndependentComplementarity, SolvesSystemsWorkedByHand) {
  Eigen::MatrixXd A(2, 2);
  A << -2, 1, 1, -2;
  // Only particle 0 compressed and particle 1 stays expanded: q = (1/2, 0), e_1 = -3 + 1/2.
  IndependentComplementarity s = solve_independent_complementarity(dense_to_sparse(A), Vector{{1, -3}}, 1, 0);
  EXPECT_TRUE(s.stable);
  EXPECT_NEAR(s.q[0], 0.5, 1e-14);
  EXPECT_EQ(s.q[1], 0.0);
  EXPECT_NEAR(s.error[1], -2.5, 1e-14);
  // Particle 1 is compressed by particle 0's push and enters: q = (19/30, 8/30) solves both.
  s = solve_independent_complementarity(dense_to_sparse(A), Vector{{1, -0.1}}, 1, 0);
  EXPECT_TRUE(s.stable);
  EXPECT_NEAR(s.q[0], 19.0 / 30, 1e-14);
  EXPECT_NEAR(s.q[1], 8.0 / 30, 1e-14);
  // Coupled the other way, both compressed: the joint solve gives q_1 < 0, so 1 leaves and
  // q = (1/2, 0), e_1 = 0.1 - 1.5 / 2.
  Eigen::MatrixXd B(2, 2);
  B << -2, -1.5, -1.5, -2;
  s = solve_independent_complementarity(dense_to_sparse(B), Vector{{1, 0.1}}, 1, 0);
  EXPECT_TRUE(s.stable);
  EXPECT_EQ(s.solves, 2);
  EXPECT_NEAR(s.q[0], 0.5, 1e-14);
  EXPECT_EQ(s.q[1], 0.0);
  EXPECT_NEAR(s.error[1], -0.65, 1e-14);
  EXPECT_LE(s.complementarity_residual_kg_m3, 1e-14);
}

// The two active-set loops (the reference's with Eigen SparseLU, the solver's with SuiteSparse)
// find the same solution on the block in a box.
TEST(IndependentComplementarity, AgreesWithTheSolversLoopOnABlockInABox) {
  const Scene s = block_in_a_box();
  const validation::CapturedDensitySolve& c = s.captured;
  const std::size_t n = c.fluid.size();
  const Vector e0 = predicted_error(s);
  std::vector<char> start(n);
  for (std::size_t i = 0; i < n; ++i) start[i] = e0[i] > 0;
  ComplementaritySettings loop;
  loop.activation_error_kg_m3 = 1e-12 * c.rest_density_kg_m3;
  const ComplementaritySolution theirs =
      solve_complementarity(s.independent.system, e0, c.dt_s, c.rest_density_kg_m3, start, loop);
  const IndependentComplementarity ours = solve_independent_complementarity(
      s.independent.system.A, e0, c.dt_s, 1e-12 * c.rest_density_kg_m3);
  ASSERT_TRUE(theirs.stable);
  ASSERT_TRUE(ours.stable);
  EXPECT_EQ(ours.active_particles, theirs.active_particles);
  // Two direct solves of the same system (relative residual 1e-10 each).
  EXPECT_LE((ours.q - theirs.q).norm() / theirs.q.norm(), 1e-9);
}

}  // namespace
}  // namespace gsph::reference
