// A bound on how far the covariance update may stretch a Gaussian. The SPH velocity gradient of a
// splashing, neighbour-deficient particle is unreliable, and its Sigma, integrated every step,
// grows into needles many particle spacings long (measured on cases/default.json after impact).
// The bound caps each principal standard deviation and the anisotropy, but never below what the
// Gaussian had before the step: a trained surface Gaussian that starts beyond the bound keeps its
// shape, it only cannot grow further.
#pragma once
#include <vector>

#include "core/particle_set.h"
#include "core/settings_fields.h"

namespace gsph::gaussian {

struct CovarianceStretchLimit {
  bool enabled = true;
  // Largest principal standard deviation over the SPH support radius h. 0.5 = 2r at h = 4r:
  // three sigmas then reach 1.5 h, the particle's own neighbourhood (a choice, not the paper's).
  double max_axis_over_support_radius = 0.5;
  // Largest ratio of principal standard deviations: 4 lets a seeded sphere (r_iso = r) become a
  // 2r x 0.5r ellipsoid but not a needle or a sheet thinner than a quarter of its length.
  double max_anisotropy = 4.0;
};

template <class V>
void visit_fields(V& v, CovarianceStretchLimit& s) {
  v.boolean("enabled", s.enabled, "bound the stretch of the covariance update");
  v.number("max_axis_over_support_radius", s.max_axis_over_support_radius, Range::open(0, 1e6),
           "largest principal std-dev / h");
  v.number("max_anisotropy", s.max_anisotropy, Range::closed(1, 1e6),
           "largest ratio of principal std-devs");
}

// The caps of one Gaussian for this step: max(bound, its value before the step) for the largest
// variance and the anisotropy. A Gaussian within the bounds up to 1e-6 relative in its largest
// variance and its squared anisotropy (definiteness tests, else closed-form eigenvalues)
// gets the bounds themselves.
struct StretchCaps {
  double largest_variance_m2;
  double anisotropy;  // sqrt(largest / smallest variance)
};
StretchCaps stretch_caps(const Mat3& before, double axis2_m2, double max_anisotropy);

// The limit by closed-form eigenvalues (no iteration), where Sigma's eigenvalues are apart by at
// least 5 % of the largest, or where the clamp treats two nearly repeated ones alike by a clear
// margin (both at one bound, or both inside the caps); returns false (Sigma untouched) elsewhere.
// `changed`: whether it changed Sigma.
bool limit_stretch_closed_form(Mat3& sigma, const StretchCaps& caps, bool& changed);

// The limit by the iterative eigen-decomposition: every case. Returns whether it changed Sigma.
bool limit_stretch_by_eigen_solver(Mat3& sigma, const StretchCaps& caps);

// Bounds one Sigma = V diag(lambda) V^T after an update against its value before the step, as
// limit_covariance_stretch below (axis_limit_m = max_axis_over_support_radius * h); returns
// whether it changed Sigma. A cheap bound on the eigenvalues skips the eigen-decomposition where
// it proves Sigma within the absolute bounds.
bool limit_stretch(Mat3& sigma, const Mat3& before, double axis_limit_m,
                   const CovarianceStretchLimit& limit);

// True when bounds on the eigenvalues of sigma alone (trace, Frobenius norm, minors; no
// decomposition) prove it positive definite with lambda_max <= largest_variance_m2 and
// lambda_max / lambda_min <= max_variance_ratio, with a margin of 1e-9 relative; false can mean
// either.
bool certainly_within_absolute_bounds(const Mat3& sigma, double largest_variance_m2,
                                      double max_variance_ratio);

// Bounds Sigma_i = V diag(lambda) V^T after an update: sqrt(lambda_max) <= max(limit, its value in
// `before`), and sqrt(lambda_max / lambda) <= max(max_anisotropy, the anisotropy in `before`).
// Returns how many particles were changed. Deterministic for any thread count.
std::size_t limit_covariance_stretch(ParticleSet& particles, const std::vector<Mat3>& before,
                                     double support_radius_m, const CovarianceStretchLimit& limit);

}  // namespace gsph::gaussian
