// Advances each Gaussian's covariance with the local velocity gradient: Sigma' = A Sigma A^T with
// the step matrix A of the chosen integrator (the paper's implicit Euler by default). Runs after
// each DFSPH step, one more pass over the fluid neighbour lists.
#pragma once
#include <optional>
#include <span>

#include "core/enum_names.h"
#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "gaussian/covariance_models.h"
#include "gaussian/covariance_stretch_limit.h"
#include "gaussian/velocity_gradient.h"
#include "sph/kernels.h"
#include "sph/neighborhood.h"

namespace gsph::gaussian {

enum class CovarianceIntegrator {
  implicit_euler,  // A = (I - dt L)^-1, the paper's update
  exponential,     // A = exp(dt L), exact for a gradient constant over the step
  cayley,          // A = (I - dt L/2)^-1 (I + dt L/2), implicit midpoint; orthogonal for skew L
};
inline constexpr EnumName<CovarianceIntegrator> kCovarianceIntegratorNames[] = {
    {"implicit_euler", CovarianceIntegrator::implicit_euler},
    {"exponential", CovarianceIntegrator::exponential},
    {"cayley", CovarianceIntegrator::cayley}};


// JSON section "covariance" of a case file.
struct CovarianceSettings {
  bool enabled = true;  // the paper updates Sigma every step
  CovarianceIntegrator integrator = CovarianceIntegrator::implicit_euler;  // the paper's rule
  VelocityGradientSettings gradient;  // keys "velocity_gradient", "min_correction_eigenvalue"
  // Reciprocal condition number 1 / (|M|_1 |M^-1|_1) below which the matrix the integrator inverts
  // counts as singular: that particle's Sigma is kept and the step reported. 1e-10 leaves six
  // digits above double round-off for the solve.
  double singular_rcond = 1e-10;
  // Keep the accumulated deformation F_i = A_n ... A_1 (for rotating SH with the flow).
  bool track_deformation = false;
  CovarianceStretchLimit stretch_limit;  // applied by the simulation after each update
  // What Sigma follows besides the flow update (covariance_models.h); "flow" is the paper's alone.
  CovarianceModelSettings shape;
};

template <class V>
void visit_fields(V& v, CovarianceSettings& s) {
  v.boolean("enabled", s.enabled, "update Sigma from the velocity gradient after each step");
  v.choice("integrator", s.integrator, kCovarianceIntegratorNames,
           "step matrix A of Sigma' = A Sigma A^T");
  v.choice("velocity_gradient", s.gradient.form,
           {{"plain", VelocityGradientForm::plain},
            {"corrected", VelocityGradientForm::corrected}},
           "SPH estimate of grad v");
  v.number("min_correction_eigenvalue", s.gradient.min_correction_eigenvalue,
           Range::open_closed(0, 1), "smallest eigenvalue of G for the corrected form (1)");
  v.number("singular_rcond", s.singular_rcond, Range::open(0, 1),
           "reciprocal condition number below which the step matrix counts as singular (1)");
  v.boolean("track_deformation", s.track_deformation,
            "accumulate F = product of step matrices (SH rotation with the flow)");
  v.section("stretch_limit", s.stretch_limit);
  v.choice("model", s.shape.model, kCovarianceModelNames,
           "flow (the paper's update) | relax_to_isotropic | yu_turk | relax_to_yu_turk");
  v.number("relaxation_time_s", s.shape.relaxation_time_s, Range::positive(),
           "s; tau of the relaxing models");
  v.number("isotropic_axis_over_support_radius", s.shape.isotropic_axis_over_support_radius,
           Range::open(0, 10), "s / h of the isotropic Sigma = s^2 I (0.25 = r)");
  v.section("yu_turk", s.shape.yu_turk);
}

// The step matrix A for one particle, or nothing if the matrix to invert is singular
// (its reciprocal condition number is below singular_rcond).
std::optional<Mat3> covariance_step_matrix(const Mat3& velocity_gradient_1_s, double dt_s,
                                           CovarianceIntegrator integrator, double singular_rcond);

struct CovarianceUpdateReport {
  std::size_t updated = 0;
  std::size_t correction_fallbacks = 0;  // corrected gradient requested, plain used (ill-conditioned G)
  std::size_t singular = 0;              // step matrix singular: Sigma (and F) left unchanged
  std::optional<Index> first_singular_particle;  // index of the first one, for the message
  double max_gradient_norm_1_s = 0;              // max Frobenius norm of L_i
  std::size_t stretch_limited = 0;  // Sigma changed by the stretch limit (advance_covariances only)
};

// Sigma_i <- A_i Sigma_i A_i^T (symmetrised), and F_i <- A_i F_i if tracked. Reads x, v, m, rho of
// the fluid; uses neighbors.fluid (self excluded). Deterministic for any thread count.
CovarianceUpdateReport update_covariances(ParticleSet& particles, const sph::Neighborhood& neighbors,
                                          const sph::Kernel& kernel, double dt_s,
                                          const CovarianceSettings& settings);

// The same update with a given gradient per particle ([n] L_i, 1/s), e.g. an analytic field.
CovarianceUpdateReport update_covariances_with_gradients(ParticleSet& particles,
                                                         const std::vector<Mat3>& gradients_1_s,
                                                         double dt_s,
                                                         const CovarianceSettings& settings);

// One step of the whole update in one pass over the particles, as the simulation runs it after
// each step: per particle, L_i from the step's stored pair gradients of the current positions
// (gradient_and_moment_from_pairs; fluid_grad_w aligned with fluid_neighbors), the step matrix,
// Sigma_i <- A_i Sigma_i A_i^T (symmetrised), F_i <- A_i F_i if tracked, then the stretch limit
// (if enabled, h = support_radius_m) against Sigma_i before the step. Deterministic for any thread
// count. The same as update_covariances followed by limit_covariance_stretch up to the rounding of
// the stored gradients to single precision and round-off.
CovarianceUpdateReport advance_covariances(ParticleSet& particles,
                                           const sph::NeighborList& fluid_neighbors,
                                           std::span<const sph::PairGradient> fluid_grad_w,
                                           double support_radius_m, double dt_s,
                                           const CovarianceSettings& settings);

}  // namespace gsph::gaussian
