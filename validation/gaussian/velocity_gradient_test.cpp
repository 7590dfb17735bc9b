// Pins gaussian/velocity_gradient.h: the plain SPH gradient equals L G for a linear field (its
// defining identity), the corrected form recovers L exactly on irregular particles, constant
// fields give zero, and ill-conditioned neighbourhoods fall back to the plain form and are counted.
#include "gaussian/velocity_gradient.h"

#include <gtest/gtest.h>

#include <random>

#include "gaussian/pair_gradient_sum.h"

namespace gsph::gaussian {
namespace {

// A jittered lattice (+-0.2 dx per coordinate) with v = L x + v0, V = dx^3.
struct Cloud {
  ParticleSet particles;
  sph::Neighborhood neighbors;
  std::vector<Index> interior;
  double h = 0;
};

Cloud jittered_cloud(const Mat3& l, unsigned seed) {
  Cloud c;
  const double dx = 0.01, rho = 1000;
  const int n = 9;
  c.h = 2 * dx;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx);
  c.particles.resize(n * n * n);
  std::size_t i = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < n; ++d, ++i) {
        const Vec3 x = Vec3(a, b, d) * dx + Vec3(jitter(rng), jitter(rng), jitter(rng));
        c.particles.position_m[i] = x;
        c.particles.velocity_m_s[i] = l * x + Vec3(0.3, -0.1, 0.2);
        c.particles.mass_kg[i] = rho * dx * dx * dx;
        c.particles.density_kg_m3[i] = rho;
        const auto inside = [&](int k) { return k >= 3 && k < n - 3; };  // 2.4 dx > h from faces
        if (inside(a) && inside(b) && inside(d)) c.interior.push_back(static_cast<Index>(i));
      }
  sph::update_neighbors(c.neighbors, c.particles.position_m, nullptr, {}, c.h);
  return c;
}

Mat3 general_gradient() {
  Mat3 l;
  l << 0.3, 1.2, -0.4, -0.7, 0.1, 0.5, 0.2, -0.9, -0.4;
  return l;
}

TEST(VelocityGradient, PlainEqualsLTimesMoment) {
  const Mat3 l = general_gradient();
  const Cloud c = jittered_cloud(l, 1);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, c.h);
  for (Index i = 0; i < c.particles.size(); ++i) {
    const GradientAndMoment gm = gradient_and_moment(c.particles, c.neighbors.fluid, kernel, i);
    // v_j - v_i = L (x_j - x_i) term by term; only the round-off of v = L x + v0 differs
    // (|v| ~ 0.3 m/s, eps |v| / dx ~ 1e-14 1/s per term, times sum V |grad W| ~ 2/dx ... ~ 1e-11).
    EXPECT_LT((gm.plain_gradient_1_s - l * gm.moment).norm(), 1e-10) << i;
    EXPECT_LT((gm.moment - gm.moment.transpose()).norm(), 1e-14 * gm.moment.norm());  // radial kernel
  }
}

TEST(VelocityGradient, StoredPairGradientsGiveTheSameSumsUpToTheirRounding) {
  // The step's pair table (sph/pair_kernels.h) of the same positions: the sums differ only by
  // the rounding of each grad W to float, at most 2^-24 per component, i.e. below
  // 1e-7 sum_j |V_j (v_j - v_i)| |grad W_ij| (1e-7 > sqrt(3) 2^-24).
  const Mat3 l = general_gradient();
  const Cloud c = jittered_cloud(l, 4);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, c.h);
  sph::PairKernels pairs;
  sph::compute_pair_kernels(pairs, kernel, c.particles.position_m, c.particles.mass_kg, {}, c.neighbors);
  std::vector<double> volumes;
  particle_volumes(c.particles, volumes);
  double worst_relative = 0;
  for (Index i = 0; i < c.particles.size(); ++i) {
    const GradientAndMoment exact = gradient_and_moment(c.particles, c.neighbors.fluid, kernel, i);
    const GradientAndMoment stored =
        gradient_and_moment_from_pairs(c.particles, volumes, c.neighbors.fluid, pairs.fluid_grad_w, i, true);
    double velocity_scale = 0, position_scale = 0;
    sph::for_each_neighbor(i, c.neighbors.fluid, [&](Index j) {
      const Vec3 r_ij = c.particles.position_m[i] - c.particles.position_m[j];
      const double volume_grad = c.particles.mass_kg[j] / c.particles.density_kg_m3[j] *
                                 kernel.gradient(r_ij).norm();
      velocity_scale += volume_grad * (c.particles.velocity_m_s[j] - c.particles.velocity_m_s[i]).norm();
      position_scale += volume_grad * r_ij.norm();
    });
    EXPECT_LE((stored.plain_gradient_1_s - exact.plain_gradient_1_s).norm(), 1e-7 * velocity_scale) << i;
    EXPECT_LE((stored.moment - exact.moment).norm(), 1e-7 * position_scale) << i;
    if (exact.plain_gradient_1_s.norm() > 0)
      worst_relative = std::max(worst_relative, (stored.plain_gradient_1_s - exact.plain_gradient_1_s).norm() /
                                                    exact.plain_gradient_1_s.norm());
    const GradientAndMoment plain_only =
        gradient_and_moment_from_pairs(c.particles, volumes, c.neighbors.fluid, pairs.fluid_grad_w, i, false);
    EXPECT_EQ(plain_only.plain_gradient_1_s, stored.plain_gradient_1_s);
    EXPECT_EQ(plain_only.moment, Mat3::Zero());
  }
  EXPECT_GT(worst_relative, 0.0);  // the rounding is there: the two paths are not the same numbers
}

TEST(VelocityGradient, VectorAndScalarPairSumsAgree) {
  // The AVX2 loop (where the build has it) and the scalar one: the same products in the same
  // order, so they may differ only by the contraction of a multiply-add, 1e-15 of the sum of the
  // magnitudes of its terms. Catches a lane or a column out of place in either loop.
  const Cloud c = jittered_cloud(general_gradient(), 6);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, c.h);
  sph::PairKernels pairs;
  sph::compute_pair_kernels(pairs, kernel, c.particles.position_m, c.particles.mass_kg, {}, c.neighbors);
  std::vector<double> volumes;
  particle_volumes(c.particles, volumes);
  for (Index i = 0; i < c.particles.size(); ++i) {
    const Mat3 scalar = weighted_difference_gradient_scalar(c.particles.velocity_m_s, volumes,
                                                            c.neighbors.fluid, pairs.fluid_grad_w, i);
    Mat3 magnitude = Mat3::Zero();
    for (Index k = c.neighbors.fluid.offsets[i]; k < c.neighbors.fluid.offsets[i + 1]; ++k) {
      const Index j = c.neighbors.fluid.indices[k];
      const Vec3 d = volumes[j] * (c.particles.velocity_m_s[j] - c.particles.velocity_m_s[i]);
      magnitude += d.cwiseAbs() * sph::stored_gradient(pairs.fluid_grad_w[k]).cwiseAbs().transpose();
    }
    const Mat3 dispatched = weighted_difference_gradient(c.particles.velocity_m_s, volumes,
                                                         c.neighbors.fluid, pairs.fluid_grad_w, i);
    EXPECT_TRUE(((dispatched - scalar).cwiseAbs().array() <= 1e-15 * magnitude.array()).all()) << i;
#if defined(__AVX2__)
    const Mat3 vector = weighted_difference_gradient_avx2(c.particles.velocity_m_s, volumes,
                                                          c.neighbors.fluid, pairs.fluid_grad_w, i);
    EXPECT_TRUE(((vector - scalar).cwiseAbs().array() <= 1e-15 * magnitude.array()).all()) << i;
    EXPECT_GT(scalar.cwiseAbs().minCoeff(), 0.0) << i;  // every entry is a real sum
#endif
  }
}

TEST(VelocityGradient, CorrectedIsExactForLinearFields) {
  const Mat3 l = general_gradient();
  for (sph::KernelType type : {sph::KernelType::cubic_spline, sph::KernelType::wendland_c2}) {
    const Cloud c = jittered_cloud(l, 2);
    const sph::Kernel kernel(type, c.h);
    VelocityGradientSettings settings;
    settings.form = VelocityGradientForm::corrected;
    const VelocityGradients g = compute_velocity_gradients(c.particles, c.neighbors.fluid, kernel, settings);
    const VelocityGradients plain = compute_velocity_gradients(c.particles, c.neighbors.fluid, kernel, {});
    double plain_worst = 0;
    for (Index i : c.interior) {
      // Round-off of the sums (1e-11, above) amplified by |G^-1| ~ 1: 1e-10 relative to |L|.
      EXPECT_LT((g.gradient_1_s[i] - l).norm(), 1e-10 * l.norm()) << kernel_name(type) << " " << i;
      plain_worst = std::max(plain_worst, (plain.gradient_1_s[i] - l).norm() / l.norm());
    }
    EXPECT_GT(plain_worst, 1e-3);  // the plain form is not exact on irregular particles
    EXPECT_EQ(plain.correction_fallbacks, 0u);
  }
}

TEST(VelocityGradient, ConstantFieldHasZeroGradient) {
  const Cloud c = jittered_cloud(Mat3::Zero(), 3);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, c.h);
  for (VelocityGradientForm form : {VelocityGradientForm::plain, VelocityGradientForm::corrected}) {
    const VelocityGradients g =
        compute_velocity_gradients(c.particles, c.neighbors.fluid, kernel, {form, 0.1});
    for (const Mat3& m : g.gradient_1_s) EXPECT_EQ(m, Mat3::Zero());  // v_j - v_i = 0 exactly
  }
}

TEST(VelocityGradient, IllConditionedMomentFallsBackToPlain) {
  // Three particles on a line: G has rank 1, the corrected form is undefined off the line.
  ParticleSet p;
  p.resize(3);
  for (Index i = 0; i < 3; ++i) {
    p.position_m[i] = Vec3(0.01 * i, 0, 0);
    p.velocity_m_s[i] = Vec3(0, 0.5 * i, 0);
    p.mass_kg[i] = 1e-3;
    p.density_kg_m3[i] = 1000;
  }
  sph::Neighborhood nb;
  sph::update_neighbors(nb, p.position_m, nullptr, {}, 0.02);
  const sph::Kernel kernel(sph::KernelType::cubic_spline, 0.02);
  const VelocityGradients corrected =
      compute_velocity_gradients(p, nb.fluid, kernel, {VelocityGradientForm::corrected, 0.1});
  const VelocityGradients plain = compute_velocity_gradients(p, nb.fluid, kernel, {});
  EXPECT_EQ(corrected.correction_fallbacks, 3u);
  for (Index i = 0; i < 3; ++i) EXPECT_EQ(corrected.gradient_1_s[i], plain.gradient_1_s[i]);
}

}  // namespace
}  // namespace gsph::gaussian
