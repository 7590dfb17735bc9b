#include "gaussian/covariance_models.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace gsph::gaussian {

void relax_covariance(Mat3& sigma, const Mat3& target, double dt_s, double relaxation_time_s) {
  const double keep = std::exp(-dt_s / relaxation_time_s);
  sigma = target + keep * (sigma - target);
}

Mat3 yu_turk_covariance(const std::vector<Vec3>& positions_m, const sph::NeighborList& neighbors, Index i,
                        double support_radius_m, double axis_m, const YuTurkSettings& settings) {
  const Mat3 isotropic = axis_m * axis_m * Mat3::Identity();
  if (int(neighbors.count(i)) < settings.min_neighbors) return isotropic;
  // Offsets from x_i keep the sums free of the positions' magnitude; x_i itself has weight 1.
  const Vec3 xi = positions_m[i];
  const double inverse_h = 1.0 / support_radius_m;
  double weight_sum = 1.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  sph::for_each_neighbor(i, neighbors, [&](Index j) {
    const Vec3 d = positions_m[j] - xi;
    const double q = d.norm() * inverse_h;
    if (q >= 1) return;
    const double w = 1.0 - q * q * q;  // Yu & Turk's isotropic weighting function
    weight_sum += w;
    first += w * d;
    second += w * d * d.transpose();
  });
  const Vec3 mean = first / weight_sum;
  const Mat3 c = second / weight_sum - mean * mean.transpose();  // weighted covariance about the mean
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(0.5 * (c + c.transpose()));
  const Vec3 lambda = eigen.eigenvalues();  // ascending
  if (!(lambda[2] > 0)) return isotropic;
  Vec3 clamped;
  for (int k = 0; k < 3; ++k) clamped[k] = std::max(lambda[k], lambda[2] / settings.max_anisotropy);
  const double geometric_mean = std::cbrt(clamped[0] * clamped[1] * clamped[2]);
  const Vec3 axes = axis_m / geometric_mean * clamped;
  const Mat3& v = eigen.eigenvectors();
  Mat3 out = v * axes.cwiseProduct(axes).asDiagonal() * v.transpose();
  return 0.5 * (out + out.transpose());
}

void apply_covariance_model(ParticleSet& particles, const sph::NeighborList& neighbors,
                            double support_radius_m, double dt_s, const CovarianceModelSettings& settings) {
  if (settings.model == CovarianceModel::flow) return;
  const double axis_m = settings.isotropic_axis_over_support_radius * support_radius_m;
  const Mat3 isotropic = axis_m * axis_m * Mat3::Identity();
  const long n = long(particles.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    const Index i = Index(k);
    Mat3& sigma = particles.covariance_m2[k];
    switch (settings.model) {
      case CovarianceModel::flow:
        break;
      case CovarianceModel::relax_to_isotropic:
        relax_covariance(sigma, isotropic, dt_s, settings.relaxation_time_s);
        break;
      case CovarianceModel::yu_turk:
        sigma = yu_turk_covariance(particles.position_m, neighbors, i, support_radius_m, axis_m, settings.yu_turk);
        break;
      case CovarianceModel::relax_to_yu_turk:
        relax_covariance(sigma,
                         yu_turk_covariance(particles.position_m, neighbors, i, support_radius_m, axis_m,
                                            settings.yu_turk),
                         dt_s, settings.relaxation_time_s);
        break;
    }
  }
}

}  // namespace gsph::gaussian
