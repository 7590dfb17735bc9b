// The stretch limit's closed-form path (gaussian/covariance_stretch_limit.h) against the iterative
// eigen-solver, on Gaussians where the dam break holds most of them: at the caps, with one or both
// thin axes below the floor, the top at or above the cap, and nearly repeated pairs. Where the
// closed form answers, Sigma must agree with the iterative path to its error bound; and it must
// answer for most of them (it is the limit's fast path).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/covariance.h"
#include "gaussian/covariance_stretch_limit.h"

namespace gsph::gaussian {
namespace {

constexpr double kCap = 1e-4;  // largest variance, m^2 (a 1 cm axis)
constexpr double kAnisotropy = 4;
// Closed-form eigenvectors of eigenvalues apart by 5 % of the largest carry O(eps / 0.05^2), about
// 9e-14; the iterative solver about 1e-15 (docs/validation.md#covariance-stretch-closed-form).
constexpr double kAgreement = 1e-13;

Mat3 random_sigma(std::mt19937& rng, const Vec3& variances) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  const Mat3 r = q.toRotationMatrix();
  const Mat3 sigma = r * variances.asDiagonal() * r.transpose();
  return 0.5 * (sigma + sigma.transpose());
}

// Variances relative to the cap as the dam break's limited Gaussians have them after one step:
// a thin axis just below the floor 1/16 and the top about the cap, the middle one anywhere apart
// from both (kind 0); the top two nearly repeated, both above the cap (1); the bottom two nearly
// repeated, both below the floor (2); a disc inside the caps, its top pair nearly repeated below the
// cap (4); the bottom two nearly repeated above the floor, the top above the cap (5): the cases the
// closed form claims. Kind 3 straddles the floor and the cap, where it may also decline.
Vec3 near_the_caps(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(0, 1);
  const double floor = 1.0 / (kAnisotropy * kAnisotropy);
  switch (kind) {
    case 0: return kCap * Vec3(floor * (1 - 0.02 * u(rng)), 0.125 + 0.775 * u(rng), 1 + 0.02 * u(rng));
    case 1: {
      const double top = 1.002 + 0.01 * u(rng);
      return kCap * Vec3(floor * (1 - 0.02 * u(rng)), top * (1 - 1e-3 * u(rng)), top);
    }
    case 2: {
      const double thin = floor * (1 - 1e-3 - 0.02 * u(rng));
      return kCap * Vec3(thin * (1 - 1e-3 * u(rng)), thin, 1 + 0.02 * u(rng));
    }
    case 4: {
      const double top = 0.9 + 0.09 * u(rng);
      return kCap * Vec3(floor * (1.05 + 0.5 * u(rng)), top * (1 - 1e-3 * u(rng)), top);
    }
    case 5: {
      const double thin = floor * (1.001 + 0.02 * u(rng));
      return kCap * Vec3(thin * (1 - 1e-4 * u(rng)), thin, 1 + 0.02 * u(rng));
    }
    default: {
      const double top = 1 + 0.02 * (u(rng) - 0.3);
      return kCap * Vec3(floor * (1 + 0.02 * (u(rng) - 0.7)), top * (1 - 0.1 * u(rng)), top);
    }
  }
}

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

double relative_difference(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

TEST(CovarianceStretchClosedForm, AgreesWithTheEigenSolverAtTheCaps) {
  std::mt19937 rng(5);
  const StretchCaps caps{kCap, kAnisotropy};
  for (int kind = 0; kind < 6; ++kind) {
    int answered = 0;
    double worst = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const Mat3 sigma = random_sigma(rng, near_the_caps(rng, kind));
      Mat3 closed = sigma, iterative = sigma;
      bool changed = false;
      const bool ok = limit_stretch_closed_form(closed, caps, changed);
      const bool iterative_changed = limit_stretch_by_eigen_solver(iterative, caps);
      if (!ok) {
        EXPECT_EQ(closed, sigma);  // untouched when it declines
        continue;
      }
      ++answered;
      worst = std::max(worst, relative_difference(closed, iterative));
      EXPECT_LE(relative_difference(closed, iterative), kAgreement) << kind << " " << trial;
      EXPECT_EQ(changed, iterative_changed) << kind << " " << trial;
    }
    if (kind != 3) {
      EXPECT_EQ(answered, 3000) << kind;  // it answers every case it claims
    }
    RecordProperty("worst_relative_difference_kind_" + std::to_string(kind), short_number(worst));
    RecordProperty("answered_kind_" + std::to_string(kind), answered);
  }
}

TEST(CovarianceStretchClosedForm, AgreesWithTheEigenSolverBeyondTheCaps) {
  // Caps larger than the bounds (a trained Gaussian that started beyond them), and Gaussians far
  // inside: the closed form must clamp as the solver does, or leave Sigma as it is.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  const StretchCaps caps{3 * kCap, 7.0};
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 v = kCap * Vec3(0.01 + 0.2 * u(rng), 0.3 + u(rng), 1 + 3 * u(rng));
    const Mat3 sigma = random_sigma(rng, v);
    Mat3 closed = sigma, iterative = sigma;
    bool changed = false;
    if (!limit_stretch_closed_form(closed, caps, changed)) continue;
    EXPECT_EQ(changed, limit_stretch_by_eigen_solver(iterative, caps)) << trial;
    EXPECT_LE(relative_difference(closed, iterative), kAgreement) << trial;
    if (!changed) {
      EXPECT_EQ(closed, sigma);
    }
  }
}

TEST(StretchCaps, AreTheBoundsForGaussiansWithinOrHeldAtThem) {
  std::mt19937 rng(3);
  const double floor = kCap / (kAnisotropy * kAnisotropy);
  for (const Vec3& v : std::vector<Vec3>{Vec3(0.5, 0.6, 0.7) * kCap, Vec3(floor, 0.4 * kCap, kCap),
                        Vec3(floor, floor, kCap), Vec3(floor, kCap, kCap)}) {
    const StretchCaps caps = stretch_caps(random_sigma(rng, v), kCap, kAnisotropy);
    EXPECT_EQ(caps.largest_variance_m2, kCap) << v.transpose();
    EXPECT_EQ(caps.anisotropy, kAnisotropy) << v.transpose();
  }
}

TEST(StretchCaps, AreTheGaussiansOwnShapeBeyondTheBounds) {
  // Beyond by 1e-3 (far above the 1e-6 tolerance): the caps are its own largest variance and
  // anisotropy, as the iterative solver gives them, also with a repeated pair (solver fallback).
  std::mt19937 rng(4);
  const double floor = kCap / (kAnisotropy * kAnisotropy);
  for (const Vec3& v : std::vector<Vec3>{Vec3(floor, 0.5 * kCap, 1.001 * kCap), Vec3(0.999 * floor, 0.5 * kCap, kCap),
                        Vec3(floor, 1.001 * kCap, 1.001 * kCap), Vec3(0.5 * floor, 0.5 * floor, kCap)}) {
    const Mat3 sigma = random_sigma(rng, v);
    const StretchCaps caps = stretch_caps(sigma, kCap, kAnisotropy);
    const Vec3 exact = Eigen::SelfAdjointEigenSolver<Mat3>(sigma, Eigen::EigenvaluesOnly).eigenvalues();
    EXPECT_NEAR(caps.largest_variance_m2, std::max(kCap, exact[2]), kAgreement * kCap) << v.transpose();
    EXPECT_NEAR(caps.anisotropy, std::max(kAnisotropy, std::sqrt(exact[2] / exact[0])), kAgreement)
        << v.transpose();
  }
}

}  // namespace
}  // namespace gsph::gaussian
