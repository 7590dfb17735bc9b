// The fluid particles, which are also the Gaussians: one structure of arrays. Particle i IS
// Gaussian i, so the Gaussian fields (covariance, opacity, SH) ride along every permutation.
#pragma once
#include <span>
#include <vector>

#include "core/types.h"

namespace gsph {

struct ParticleSet {
  // Physics (SI units).
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_s;
  std::vector<double> mass_kg;
  std::vector<double> density_kg_m3;
  std::vector<double> pressure_pa;
  // DFSPH warm-start values (Bender & Koschier 2017, Sec. 4.3): kappa of the last step's solves,
  // stored per particle so that they follow the particles through a spatial reordering.
  std::vector<double> kappa_density;
  std::vector<double> kappa_divergence;

  // Gaussian fields. Covariance is the activated Sigma (m^2), symmetric positive definite.
  std::vector<Mat3> covariance_m2;
  std::vector<double> opacity;  // activated, in [0, 1]
  int sh_degree = 0;            // 0..3; coefficients per channel = (sh_degree + 1)^2
  // [n][(sh_degree+1)^2][3]: coefficient-major, then R,G,B (the 3DGS basis order, see sh.h).
  std::vector<float> sh_coefficients;
  // Accumulated deformation F (product of the covariance-update matrices); optional (may be empty).
  std::vector<Mat3> deformation;

  // Bookkeeping.
  std::vector<Index> id;             // index in the input; stable across permutations
  std::vector<std::uint8_t> seeded;  // 1 = seeded by the internal filling, 0 = a trained Gaussian

  std::size_t size() const { return position_m.size(); }
  int sh_coefficients_per_channel() const { return (sh_degree + 1) * (sh_degree + 1); }

  // Resizes every per-particle field to n (new entries: zero state, identity covariance, id = index).
  void resize(std::size_t n);

  // new[i] = old[order[i]] for every field; order must be a permutation of 0..size()-1.
  // A new field is one line in visit_particle_fields (core/particle_set_fields.h), not here.
  void permute(std::span<const Index> order);

  // Appends particle `i` of `other` (same sh_degree) to this set.
  void append_from(const ParticleSet& other, std::size_t i);
};

// Total mass and centre of mass, summed in index order (deterministic).
double total_mass_kg(const ParticleSet& particles);
Vec3 centre_of_mass_m(const ParticleSet& particles);

}  // namespace gsph
