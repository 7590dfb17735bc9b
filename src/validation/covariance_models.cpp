#include "validation/covariance_models.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "gaussian/covariance_models.h"
#include "gaussian/covariance_update.h"

namespace gsph::validation {

sph::NeighborList neighbours_by_direct_search(const std::vector<Vec3>& positions_m, double radius_m) {
  sph::NeighborList list;
  list.offsets.push_back(0);
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    for (std::size_t j = 0; j < positions_m.size(); ++j)
      if (j != i && (positions_m[j] - positions_m[i]).norm() < radius_m) list.indices.push_back(Index(j));
    list.offsets.push_back(Index(list.indices.size()));
  }
  return list;
}

namespace {

using gaussian::CovarianceModel;
using gaussian::CovarianceModelSettings;

constexpr double kDx = 1.0 / 64;  // lattice spacing 2r, m (exact in binary)
constexpr double kH = 2 * kDx;    // h = 4r
constexpr double kAxis = kH / 4;  // s = r: isotropic_axis_over_support_radius 0.25

double relative(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

Mat3 random_covariance(std::mt19937& rng) {
  std::uniform_real_distribution<double> scale(0.5 * kDx, 2 * kDx);
  std::normal_distribution<double> normal;
  const Mat3 q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  const Vec3 s(scale(rng), scale(rng), scale(rng));
  return q * s.cwiseProduct(s).asDiagonal() * q.transpose();
}

// Lattice points (a, b, c) dx with a, b in [-n, n] and c in [c_min, c_max].
std::vector<Vec3> lattice(int n, int c_min, int c_max) {
  std::vector<Vec3> x;
  for (int c = c_min; c <= c_max; ++c)
    for (int b = -n; b <= n; ++b)
      for (int a = -n; a <= n; ++a) x.emplace_back(a * kDx, b * kDx, c * kDx);
  return x;
}

Index index_of(const std::vector<Vec3>& x, const Vec3& p) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if ((x[i] - p).norm() < 1e-12) return Index(i);
  return 0;
}

struct Shape {
  double ratio;              // largest over smallest principal standard deviation
  double normal_alignment;   // |e_smallest . normal|
  double det_rel_error;      // |det / s^6 - 1|
};
Shape shape_of(const Mat3& sigma, const Vec3& normal) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sigma);
  const Vec3 l = eigen.eigenvalues();
  return {std::sqrt(l[2] / l[0]), std::abs(eigen.eigenvectors().col(0).dot(normal)),
          std::abs(sigma.determinant() / std::pow(kAxis, 6) - 1)};
}

// The face particle's principal values, enumerated: neighbours (a, b, c) dx with c <= 0 within h,
// itself with weight 1, w = 1 - (d/h)^3; by the lattice's symmetry about the normal the weighted
// covariance is diag(C_t, C_t, C_n). Returns C_t / max(C_n, C_t / k_r), the axis ratio.
double enumerated_face_ratio(double max_anisotropy) {
  double w_sum = 0, z_sum = 0, xx = 0, zz = 0;
  for (int c = -2; c <= 0; ++c)
    for (int b = -2; b <= 2; ++b)
      for (int a = -2; a <= 2; ++a) {
        const double d = kDx * std::sqrt(double(a * a + b * b + c * c));
        if (d >= kH) continue;
        const double w = 1 - std::pow(d / kH, 3);
        w_sum += w;
        z_sum += w * c * kDx;
        xx += w * a * a * kDx * kDx;
        zz += w * c * c * kDx * kDx;
      }
  const double mean_z = z_sum / w_sum;
  const double c_t = xx / w_sum, c_n = zz / w_sum - mean_z * mean_z;
  return c_t / std::max(c_n, c_t / max_anisotropy);
}

}  // namespace

CaseResult run_covariance_models(const CaseOptions& /*options*/) {
  CaseResult r;
  r.name = "covariance_models";
  std::mt19937 rng(45);
  const char* round_off = "round-off: the closed form holds to the last bits; 1e-12 allows 100-1000 steps";

  // Relaxation at rest: Sigma_N = s^2 I + (Sigma_0 - s^2 I) exp(-N dt / tau) exactly.
  {
    CovarianceModelSettings model;
    model.model = CovarianceModel::relax_to_isotropic;
    model.relaxation_time_s = 0.05;
    const double dt = 0.01;
    const int steps = 100;
    ParticleSet p;
    p.resize(10);
    std::vector<Mat3> initial;
    for (Mat3& s : p.covariance_m2) initial.push_back(s = random_covariance(rng));
    const sph::NeighborList none = neighbours_by_direct_search(p.position_m, 0);
    for (int k = 0; k < steps; ++k) gaussian::apply_covariance_model(p, none, kH, dt, model);
    const Mat3 target = kAxis * kAxis * Mat3::Identity();
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      worst = std::max(worst, relative(p.covariance_m2[i],
                                       target + std::exp(-steps * dt / model.relaxation_time_s) * (initial[i] - target)));
    r.at_most_round_off("relax_to_isotropic.at_rest.max_rel_error", worst, 1e-12, round_off);
  }

  // Simple shear L = gamma e_x e_y^T with relaxation (Oldroyd-B). Implicit Euler is exact for the
  // nilpotent shear (A = I + g, g = gamma dt), so the split step S' = E (A S A^T) + (1 - E) I,
  // E = exp(-dt/tau), S = Sigma / s^2, has the fixed point S_yy = S_zz = 1,
  // S_xy = E g / (1 - E), S_xx = 1 + E (2 g S_xy + g^2) / (1 - E); as dt -> 0 it tends to
  // Oldroyd-B's steady state S_xy = Wi, S_xx = 1 + 2 Wi^2 (Wi = gamma tau) at first order.
  {
    const double gamma = 2, tau = 0.1, wi = gamma * tau;
    Mat3 l = Mat3::Zero();
    l(0, 1) = gamma;
    Mat3 continuous = Mat3::Identity();
    continuous(0, 1) = continuous(1, 0) = wi;
    continuous(0, 0) = 1 + 2 * wi * wi;
    std::vector<double> errors;
    double worst_fixed = 0;
    for (double dt : {0.01, 0.005, 0.0025}) {
      CovarianceModelSettings model;
      model.model = CovarianceModel::relax_to_isotropic;
      model.relaxation_time_s = tau;
      gaussian::CovarianceSettings flow;
      flow.stretch_limit.enabled = false;
      ParticleSet p;
      p.resize(1);
      p.covariance_m2[0] = kAxis * kAxis * Mat3::Identity();
      const sph::NeighborList none = neighbours_by_direct_search(p.position_m, 0);
      const int steps = int(std::lround(8.0 / dt));  // 80 tau: E^N = exp(-80) below round-off
      for (int k = 0; k < steps; ++k) {
        gaussian::update_covariances_with_gradients(p, {l}, dt, flow);
        gaussian::apply_covariance_model(p, none, kH, dt, model);
      }
      const Mat3 s = p.covariance_m2[0] / (kAxis * kAxis);
      const double e = std::exp(-dt / tau), g = gamma * dt;
      Mat3 fixed = Mat3::Identity();
      fixed(0, 1) = fixed(1, 0) = e * g / (1 - e);
      fixed(0, 0) = 1 + e * (2 * g * fixed(0, 1) + g * g) / (1 - e);
      worst_fixed = std::max(worst_fixed, relative(s, fixed));
      errors.push_back((s - continuous).norm() / continuous.norm());
      r.report("relax_to_isotropic.steady_shear.dt" + std::to_string(dt).substr(0, 6) + ".error_vs_oldroyd_b",
               errors.back(), "first order in dt");
    }
    r.at_most_round_off("relax_to_isotropic.steady_shear.max_rel_error_vs_discrete_fixed_point", worst_fixed, 1e-12,
              "theory: the split step's fixed point in closed form; round-off of 800-3200 steps");
    const char* order = "theory: Lie splitting is first order, ratio 2 as dt halves; +-5 % for the next term "
                        "(dt / (12 tau) <= 0.8 % here)";
    r.near("relax_to_isotropic.steady_shear.error_ratio.dt0.01_to_0.005", errors[0] / errors[1], 2, 0.1, order);
    r.near("relax_to_isotropic.steady_shear.error_ratio.dt0.005_to_0.0025", errors[1] / errors[2], 2, 0.1, order);
  }

  gaussian::YuTurkSettings yu_turk;
  const Mat3 isotropic = kAxis * kAxis * Mat3::Identity();
  // Inside a lattice: the weighted covariance of a full neighbourhood is isotropic (cubic symmetry).
  {
    const std::vector<Vec3> x = lattice(3, -3, 3);
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    const Mat3 sigma = gaussian::yu_turk_covariance(x, list, index_of(x, Vec3::Zero()), kH, kAxis, yu_turk);
    r.at_most_round_off("yu_turk.interior.rel_deviation_from_isotropic", relative(sigma, isotropic), 1e-12,
              "theory: a second-rank tensor with cubic symmetry is a multiple of I; round-off");
  }
  // On a flat face: flat along the normal, the ratio of the enumerated moments, the volume kept.
  {
    const std::vector<Vec3> x = lattice(3, -3, 0);
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    const Shape face =
        shape_of(gaussian::yu_turk_covariance(x, list, index_of(x, Vec3::Zero()), kH, kAxis, yu_turk), Vec3::UnitZ());
    const double expected = enumerated_face_ratio(yu_turk.max_anisotropy);
    r.near("yu_turk.face.axis_ratio", face.ratio, expected, 1e-12 * expected,
           "theory: the face particle's weighted moments enumerated over its lattice offsets; round-off");
    r.at_least("yu_turk.face.normal_alignment", face.normal_alignment, 1 - 1e-12,
               "theory: the face normal is a symmetry axis, and the thinnest; round-off");
    r.at_most_round_off("yu_turk.face.det_rel_error", face.det_rel_error, 1e-12, "definition: det Sigma = s^6; round-off");
    r.report("yu_turk.face.expected_axis_ratio", expected, "enumerated");
  }
  // A one-layer sheet: no spread along the normal, so the clamp sets the ratio to k_r.
  {
    const std::vector<Vec3> x = lattice(3, 0, 0);
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    const Shape sheet =
        shape_of(gaussian::yu_turk_covariance(x, list, index_of(x, Vec3::Zero()), kH, kAxis, yu_turk), Vec3::UnitZ());
    r.near("yu_turk.sheet.axis_ratio", sheet.ratio, yu_turk.max_anisotropy, 1e-12 * yu_turk.max_anisotropy,
           "definition: sigma_3 = 0 is clamped to sigma_1 / k_r (Yu & Turk); round-off");
    r.at_least("yu_turk.sheet.normal_alignment", sheet.normal_alignment, 1 - 1e-12, "theory: symmetry; round-off");
  }
  // Below N_eps neighbours: s^2 I exactly.
  {
    const std::vector<Vec3> x = {Vec3::Zero(), Vec3(kDx, 0, 0), Vec3(0, kDx, 0)};
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    const Mat3 sigma = gaussian::yu_turk_covariance(x, list, 0, kH, kAxis, yu_turk);
    r.at_most("yu_turk.sparse.rel_deviation_from_isotropic", relative(sigma, isotropic), 0,
              "definition: fewer than N_eps neighbours give s^2 I (Yu & Turk)");
  }
  // Turned and moved with the cloud: Sigma(Q x + t) = Q Sigma(x) Q^T.
  {
    std::uniform_real_distribution<double> jitter(-0.3 * kDx, 0.3 * kDx);
    std::vector<Vec3> x = lattice(3, -3, 1);
    for (Vec3& p : x) p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    std::normal_distribution<double> normal;
    const Mat3 q = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    const Vec3 shift(0.3, -0.2, 0.7);
    std::vector<Vec3> turned;
    for (const Vec3& p : x) turned.push_back(q * p + shift);
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    const sph::NeighborList turned_list = neighbours_by_direct_search(turned, kH);
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Mat3 a = gaussian::yu_turk_covariance(x, list, Index(i), kH, kAxis, yu_turk);
      const Mat3 b = gaussian::yu_turk_covariance(turned, turned_list, Index(i), kH, kAxis, yu_turk);
      worst = std::max(worst, relative(b, q * a * q.transpose()));
    }
    r.at_most_round_off("yu_turk.turned_cloud.max_rel_error", worst, 1e-10,
              "theory: the weighted PCA is equivariant; round-off, with eigenvector errors O(eps / gap) for "
              "nearly repeated principal values of the jittered cloud");
  }
  // The blend at rest: Sigma_N - Sigma_YT = (Sigma_0 - Sigma_YT) exp(-N dt / tau).
  {
    ParticleSet p;
    const std::vector<Vec3> x = lattice(2, -2, 0);
    p.resize(x.size());
    p.position_m = x;
    std::vector<Mat3> initial;
    for (Mat3& s : p.covariance_m2) initial.push_back(s = random_covariance(rng));
    const sph::NeighborList list = neighbours_by_direct_search(x, kH);
    CovarianceModelSettings model;
    model.model = CovarianceModel::relax_to_yu_turk;
    model.relaxation_time_s = 0.05;
    const double dt = 0.01;
    const int steps = 100;
    for (int k = 0; k < steps; ++k) gaussian::apply_covariance_model(p, list, kH, dt, model);
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Mat3 target = gaussian::yu_turk_covariance(x, list, Index(i), kH, kAxis, model.yu_turk);
      worst = std::max(worst, relative(p.covariance_m2[i],
                                       target + std::exp(-steps * dt / model.relaxation_time_s) * (initial[i] - target)));
    }
    r.at_most_round_off("relax_to_yu_turk.at_rest.max_rel_error", worst, 1e-12, round_off);
  }
  return r;
}

}  // namespace gsph::validation
