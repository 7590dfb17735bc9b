// What a Gaussian's covariance follows besides (or instead of) the flow: the paper's update
// Sigma' = A Sigma A^T alone (the reference), a fading memory of the deformation (relaxation toward
// an isotropic Sigma, the conformation tensor of an Oldroyd-B fluid), the anisotropic kernels of
// Yu & Turk 2013 (Sigma from the weighted distribution of the neighbours), or the flow update
// relaxed toward those kernels. The fluid never reads Sigma: each model changes only the picture.
// Compared by the rendering fidelity in docs/findings/rendering_fidelity.md.
#pragma once
#include <vector>

#include "core/enum_names.h"
#include "core/particle_set.h"
#include "core/settings_fields.h"
#include "sph/neighborhood.h"

namespace gsph::gaussian {

enum class CovarianceModel {
  flow,                // Sigma' = A Sigma A^T with the stretch limit: the paper's update
  relax_to_isotropic,  // flow, then Sigma -> s^2 I with time scale tau (Oldroyd-B)
  yu_turk,             // Sigma from the weighted PCA of the neighbours, every step (no memory)
  relax_to_yu_turk,    // flow, then Sigma -> Sigma_YT with time scale tau
};
inline constexpr EnumName<CovarianceModel> kCovarianceModelNames[] = {
    {"flow", CovarianceModel::flow},
    {"relax_to_isotropic", CovarianceModel::relax_to_isotropic},
    {"yu_turk", CovarianceModel::yu_turk},
    {"relax_to_yu_turk", CovarianceModel::relax_to_yu_turk}};

// Yu & Turk 2013 (ACM TOG 32(1), "Reconstructing surfaces of particle-based fluids using
// anisotropic kernels"): weighted mean and covariance of the neighbours with w = 1 - (d/h)^3,
// principal values clamped to sigma_k >= sigma_1 / k_r, isotropic below N_eps neighbours. Here
// the principal axes are taken proportional to the clamped principal values (their kernel's
// lengths h k_s sigma_k), scaled so that det Sigma = s^6: each Gaussian keeps the volume of the
// isotropic one (their global k_s makes surface kernels thinner; a Gaussian must still cover its
// water). Their smoothing of the kernel centres is not applied: Gaussian i stays at particle i.
struct YuTurkSettings {
  double max_anisotropy = 4.0;  // k_r (Yu & Turk: 4)
  // N_eps: with h = 4r a particle inside the lattice has 26 neighbours, on a flat face 17, in a
  // one-layer sheet 8; below 6 (a droplet, a pair, a short chain) no direction is trusted.
  int min_neighbors = 6;
};

template <class V>
void visit_fields(V& v, YuTurkSettings& s) {
  v.number("max_anisotropy", s.max_anisotropy, Range::closed(1, 100), "k_r: sigma_k >= sigma_1 / k_r");
  v.integer("min_neighbors", s.min_neighbors, Range::closed(0, 1000), "N_eps: fewer neighbours -> isotropic");
}

struct CovarianceModelSettings {
  CovarianceModel model = CovarianceModel::flow;
  // tau of the relaxing models: the memory of the deformation fades as exp(-t / tau).
  double relaxation_time_s = 0.05;
  // s / h of the isotropic Sigma = s^2 I (0.25 = r at h = 4r, the seeds' Sigma0) and the volume
  // scale of the Yu & Turk Sigma.
  double isotropic_axis_over_support_radius = 0.25;
  YuTurkSettings yu_turk;
};

// One relaxation step of d Sigma / dt = -(Sigma - target) / tau, solved exactly over dt:
// Sigma <- target + (Sigma - target) exp(-dt / tau): the relaxation term of the conformation
// equation of an Oldroyd-B fluid, dC/dt = L C + C L^T - (C - C_eq) / tau (Oldroyd 1950, Proc. R.
// Soc. A 200; Bird, Armstrong & Hassager 1987, vol. 1); its flow term is the update before it
// (Lie splitting, first order in dt).
void relax_covariance(Mat3& sigma, const Mat3& target, double dt_s, double relaxation_time_s);

// Yu & Turk's Sigma of particle i from its neighbours within h (the list excludes i; i is in the
// sum with weight 1), scaled to det = s^6 with s = axis_m.
Mat3 yu_turk_covariance(const std::vector<Vec3>& positions_m, const sph::NeighborList& neighbors, Index i,
                        double support_radius_m, double axis_m, const YuTurkSettings& settings);

// The model's step after the flow update of this step (none for `flow`; for `yu_turk` the flow
// update is not needed). Deterministic for any thread count.
void apply_covariance_model(ParticleSet& particles, const sph::NeighborList& neighbors,
                            double support_radius_m, double dt_s, const CovarianceModelSettings& settings);

}  // namespace gsph::gaussian
