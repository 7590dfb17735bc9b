// Pins gaussian/covariance_update.h: every integrator keeps Sigma symmetric positive definite,
// rigid rotations keep eigenvalues where the integrator is orthogonal, a singular step matrix is
// reported and not applied, F accumulates the step matrices, results are the same for 1 and 2
// threads, and the "covariance" case-file section reads and rejects as documented.
#include "gaussian/covariance_update.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "core/errors.h"
#include "core/covariance.h"
#include "io/case_reader.h"

namespace gsph::gaussian {
namespace {

const char* name_of(CovarianceIntegrator i) {
  return i == CovarianceIntegrator::implicit_euler ? "implicit_euler"
         : i == CovarianceIntegrator::exponential  ? "exponential"
                                                   : "cayley";
}

class Integrators : public ::testing::TestWithParam<CovarianceIntegrator> {};

ParticleSet random_gaussians(std::size_t n, unsigned seed) {
  ParticleSet p;
  p.resize(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < n; ++i)
    p.covariance_m2[i] = covariance_from_scale_rotation(
        Vec3(1 + 0.5 * u(rng), 0.5 + 0.2 * u(rng), 0.1 + 0.05 * u(rng)) * 1e-2,
        Eigen::Quaterniond(u(rng) + 2, u(rng), u(rng), u(rng)));
  return p;
}

TEST_P(Integrators, KeepsSigmaSymmetricPositiveDefinite) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  ParticleSet p = random_gaussians(100, 1);
  std::vector<Mat3> gradients(p.size());
  for (Mat3& l : gradients) l = Mat3::NullaryExpr([&] { return 20.0 * u(rng); });
  CovarianceSettings settings;
  settings.integrator = GetParam();
  for (int step = 0; step < 50; ++step) {
    const CovarianceUpdateReport report = update_covariances_with_gradients(p, gradients, 1e-3, settings);
    EXPECT_EQ(report.singular, 0u);
  }
  for (const Mat3& s : p.covariance_m2) {
    EXPECT_EQ(s, s.transpose());  // symmetrised every step
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(s).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Integrators, TrackedDeformationReproducesSigma) {
  ParticleSet p = random_gaussians(10, 2);
  const std::vector<Mat3> initial = p.covariance_m2;
  std::vector<Mat3> gradients(p.size());
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Mat3& l : gradients) l = Mat3::NullaryExpr([&] { return 5.0 * u(rng); });
  CovarianceSettings settings;
  settings.integrator = GetParam();
  settings.track_deformation = true;
  for (int step = 0; step < 20; ++step) update_covariances_with_gradients(p, gradients, 1e-2, settings);
  ASSERT_EQ(p.deformation.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Mat3 expected = p.deformation[i] * initial[i] * p.deformation[i].transpose();
    // Both are products of the same 20 matrices, grouped differently: round-off ~20 eps.
    EXPECT_LT((p.covariance_m2[i] - expected).norm(), 1e-13 * expected.norm()) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(All, Integrators,
                         ::testing::Values(CovarianceIntegrator::implicit_euler,
                                           CovarianceIntegrator::exponential,
                                           CovarianceIntegrator::cayley),
                         [](const auto& info) { return std::string(name_of(info.param)); });

TEST(CovarianceUpdate, RigidRotationKeepsEigenvaluesForOrthogonalIntegrators) {
  Mat3 l = Mat3::Zero();
  l(0, 1) = -3.0;
  l(1, 0) = 3.0;
  for (CovarianceIntegrator integrator : {CovarianceIntegrator::exponential, CovarianceIntegrator::cayley}) {
    ParticleSet p = random_gaussians(5, 3);
    const std::vector<Mat3> initial = p.covariance_m2;
    CovarianceSettings settings;
    settings.integrator = integrator;
    for (int step = 0; step < 100; ++step)
      update_covariances_with_gradients(p, std::vector<Mat3>(p.size(), l), 1e-2, settings);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 before = Eigen::SelfAdjointEigenSolver<Mat3>(initial[i]).eigenvalues();
      const Vec3 after = Eigen::SelfAdjointEigenSolver<Mat3>(p.covariance_m2[i]).eigenvalues();
      // exp and Cayley of a skew matrix are orthogonal: 100 steps of round-off, ~1e-14 relative.
      EXPECT_LT((after - before).norm(), 1e-12 * before.norm()) << name_of(integrator);
    }
  }
}

TEST(CovarianceUpdate, SingularStepMatrixIsReportedNotApplied) {
  ParticleSet p = random_gaussians(3, 5);
  const std::vector<Mat3> initial = p.covariance_m2;
  const double dt = 0.5;
  // Particle 1: I - dt L = 0 for implicit Euler (L = I/dt); I - dt L/2 = 0 for Cayley (L = 2I/dt).
  for (auto [integrator, scale] : {std::pair{CovarianceIntegrator::implicit_euler, 1.0},
                                   std::pair{CovarianceIntegrator::cayley, 2.0}}) {
    std::vector<Mat3> gradients(3, Mat3::Zero());
    gradients[1] = Mat3::Identity() * scale / dt;
    CovarianceSettings settings;
    settings.integrator = integrator;
    ParticleSet q = p;
    const CovarianceUpdateReport report = update_covariances_with_gradients(q, gradients, dt, settings);
    EXPECT_EQ(report.singular, 1u);
    EXPECT_EQ(report.updated, 2u);
    ASSERT_TRUE(report.first_singular_particle.has_value());
    EXPECT_EQ(*report.first_singular_particle, 1u);
    EXPECT_EQ(q.covariance_m2[1], initial[1]);
    EXPECT_TRUE(q.covariance_m2[1].allFinite());
  }
}

TEST(CovarianceUpdate, DisabledLeavesSigmaAlone) {
  ParticleSet p = random_gaussians(4, 7);
  const std::vector<Mat3> initial = p.covariance_m2;
  CovarianceSettings settings;
  settings.enabled = false;
  update_covariances_with_gradients(p, std::vector<Mat3>(4, Mat3::Identity()), 0.1, settings);
  EXPECT_EQ(p.covariance_m2, initial);
}

TEST(CovarianceUpdate, SameResultForOneAndTwoThreads) {
  // A jittered cloud through the full SPH path (gradient gather + update).
  ParticleSet p = random_gaussians(600, 8);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 0.1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position_m[i] = Vec3(u(rng), u(rng), u(rng));
    p.velocity_m_s[i] = Vec3(u(rng), u(rng), u(rng)) * 10.0;
    p.mass_kg[i] = 1e-3;
    p.density_kg_m3[i] = 1000;
  }
  sph::Neighborhood nb;
  sph::update_neighbors(nb, p.position_m, nullptr, {}, 0.025);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, 0.025);
  CovarianceSettings settings;
  settings.gradient.form = VelocityGradientForm::corrected;
  ParticleSet one = p, two = p;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const CovarianceUpdateReport r1 = update_covariances(one, nb, kernel, 1e-3, settings);
  omp_set_num_threads(2);
  const CovarianceUpdateReport r2 = update_covariances(two, nb, kernel, 1e-3, settings);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.covariance_m2, two.covariance_m2);  // bitwise
  EXPECT_EQ(r1.correction_fallbacks, r2.correction_fallbacks);
  EXPECT_EQ(r1.max_gradient_norm_1_s, r2.max_gradient_norm_1_s);
}

// A jittered cloud in a random velocity field, half of its Gaussians beyond the stretch limit's
// absolute bounds, with its neighbour lists and pair table (as a simulation step has them).
struct StepScene {
  ParticleSet particles;
  sph::Neighborhood neighbors;
  sph::PairKernels pairs;
  double h = 0.025;
};

StepScene step_scene() {
  StepScene s;
  s.particles = random_gaussians(600, 8);  // std-devs 5-15, 3-7, 0.5-1.5 mm
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 0.1);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.position_m[i] = Vec3(u(rng), u(rng), u(rng));
    s.particles.velocity_m_s[i] = Vec3(u(rng), u(rng), u(rng)) * 10.0;
    s.particles.mass_kg[i] = 1e-3;
    s.particles.density_kg_m3[i] = 1000;
    if (i % 2 == 0) s.particles.covariance_m2[i] = 2e-5 * Mat3::Identity();  // within the bounds
  }
  sph::update_neighbors(s.neighbors, s.particles.position_m, nullptr, {}, s.h);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, s.h);
  sph::compute_pair_kernels(s.pairs, kernel, s.particles.position_m, s.particles.mass_kg, {}, s.neighbors);
  return s;
}

CovarianceUpdateReport advance(StepScene& s, double dt_s, const CovarianceSettings& settings) {
  return advance_covariances(s.particles, s.neighbors.fluid, s.pairs.fluid_grad_w, s.h, dt_s, settings);
}

TEST(AdvanceCovariances, SameResultForOneAndTwoThreads) {
  for (VelocityGradientForm form : {VelocityGradientForm::plain, VelocityGradientForm::corrected}) {
    StepScene one = step_scene();
    StepScene two = one;
    CovarianceSettings settings;
    settings.gradient.form = form;
    settings.track_deformation = true;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    CovarianceUpdateReport r1, r2;
    for (int step = 0; step < 3; ++step) r1 = advance(one, 2e-3, settings);
    omp_set_num_threads(2);
    for (int step = 0; step < 3; ++step) r2 = advance(two, 2e-3, settings);
    omp_set_num_threads(threads);
    EXPECT_EQ(one.particles.covariance_m2, two.particles.covariance_m2);  // bitwise
    EXPECT_EQ(one.particles.deformation, two.particles.deformation);
    EXPECT_EQ(r1.stretch_limited, r2.stretch_limited);
    EXPECT_GT(r1.stretch_limited, 0u);  // the limit ran, not only its cheap skip
    EXPECT_EQ(r1.correction_fallbacks, r2.correction_fallbacks);
    EXPECT_EQ(r1.max_gradient_norm_1_s, r2.max_gradient_norm_1_s);
    EXPECT_EQ(r1.updated, one.particles.size());
  }
}

TEST(AdvanceCovariances, IsTheUpdateThenTheLimitWithTheStoredGradients) {
  // The fused pass is, per particle, exactly the separate passes fed with the same gradients.
  StepScene fused = step_scene();
  ParticleSet separate = fused.particles;
  CovarianceSettings settings;
  settings.track_deformation = true;
  std::vector<Mat3> gradients(separate.size());
  std::vector<double> volumes;
  particle_volumes(separate, volumes);
  for (Index i = 0; i < separate.size(); ++i)
    gradients[i] = gradient_and_moment_from_pairs(separate, volumes, fused.neighbors.fluid, fused.pairs.fluid_grad_w,
                                                  i, false).plain_gradient_1_s;
  const CovarianceUpdateReport report = advance(fused, 2e-3, settings);
  const std::vector<Mat3> before = separate.covariance_m2;
  const CovarianceUpdateReport separate_report =
      update_covariances_with_gradients(separate, gradients, 2e-3, settings);
  const std::size_t limited = limit_covariance_stretch(separate, before, fused.h, settings.stretch_limit);
  EXPECT_EQ(fused.particles.covariance_m2, separate.covariance_m2);  // bitwise
  EXPECT_EQ(fused.particles.deformation, separate.deformation);
  EXPECT_EQ(report.stretch_limited, limited);
  EXPECT_GT(limited, 0u);
  EXPECT_EQ(report.max_gradient_norm_1_s, separate_report.max_gradient_norm_1_s);
}

TEST(AdvanceCovariances, MatchesTheKernelEvaluatingPathUpToTheGradientRounding) {
  // update_covariances evaluates grad W again in double; the stored table rounds it to float
  // (relative 6e-8 per component): L by ~1e-7 relative at most, Sigma = A Sigma A^T by about
  // 2 dt |L| 1e-7 with dt |L| ~ 0.2 here; a pair table of other positions would differ by % .
  StepScene fused = step_scene();
  ParticleSet evaluated = fused.particles;
  const sph::Kernel kernel(sph::KernelType::cubic_spline, fused.h);
  const CovarianceSettings settings;
  const std::vector<Mat3> before = evaluated.covariance_m2;
  advance(fused, 2e-3, settings);
  update_covariances(evaluated, fused.neighbors, kernel, 2e-3, settings);
  limit_covariance_stretch(evaluated, before, fused.h, settings.stretch_limit);
  double worst = 0, moved = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    worst = std::max(worst, (fused.particles.covariance_m2[i] - evaluated.covariance_m2[i]).norm() /
                                evaluated.covariance_m2[i].norm());
    moved = std::max(moved, (evaluated.covariance_m2[i] - before[i]).norm() / before[i].norm());
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(moved, 1e-2);  // the step does change Sigma
}

TEST(CovarianceStepMatrix, InvertsTheImplicitMatrices) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 1e-2;
  for (int trial = 0; trial < 100; ++trial) {
    const Mat3 l = Mat3::NullaryExpr([&] { return 30.0 * u(rng); });
    const Mat3 m = Mat3::Identity() - dt * l;
    const std::optional<Mat3> euler = covariance_step_matrix(l, dt, CovarianceIntegrator::implicit_euler, 1e-10);
    const std::optional<Mat3> cayley = covariance_step_matrix(l, dt, CovarianceIntegrator::cayley, 1e-10);
    ASSERT_TRUE(euler && cayley);
    EXPECT_LT((m * *euler - Mat3::Identity()).norm(), 1e-14) << trial;
    const Mat3 half = 0.5 * dt * l;
    EXPECT_LT(((Mat3::Identity() - half) * *cayley - (Mat3::Identity() + half)).norm(), 1e-14) << trial;
  }
  // I - dt L = diag(c, 1, 1) has rcond = c: singular below the threshold, inverted above it.
  for (auto [c, invertible] : {std::pair{1e-12, false}, std::pair{1e-9, true}}) {
    Mat3 l = Mat3::Zero();
    l(0, 0) = (1 - c) / dt;
    EXPECT_EQ(covariance_step_matrix(l, dt, CovarianceIntegrator::implicit_euler, 1e-10).has_value(),
              invertible) << c;
  }
}

TEST(CovarianceSettings, ReadsTheCaseFileSection) {
  CovarianceSettings s;
  io::read_settings(nlohmann::json::parse(R"({"integrator": "cayley", "velocity_gradient": "corrected",
                                              "min_correction_eigenvalue": 0.2, "track_deformation": true})"),
                    "case.json", "covariance", s);
  EXPECT_EQ(s.integrator, CovarianceIntegrator::cayley);
  EXPECT_EQ(s.gradient.form, VelocityGradientForm::corrected);
  EXPECT_EQ(s.gradient.min_correction_eigenvalue, 0.2);
  EXPECT_TRUE(s.track_deformation);
  EXPECT_EQ(io::write_settings(s)["integrator"], "cayley");
  CovarianceSettings defaults;
  EXPECT_EQ(io::write_settings(defaults)["integrator"], "implicit_euler");  // the paper's rule
  EXPECT_EQ(io::write_settings(defaults)["velocity_gradient"], "plain");    // the paper's formula
  try {
    io::read_settings(nlohmann::json::parse(R"({"integrator": "rk4"})"), "case.json", "covariance", s);
    FAIL() << "rk4 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("implicit_euler, exponential, cayley"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::read_settings(nlohmann::json::parse(R"({"integrater": "cayley"})"), "case.json",
                                 "covariance", s),
               InputError);
}

}  // namespace
}  // namespace gsph::gaussian
