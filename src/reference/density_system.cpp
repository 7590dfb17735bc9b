#include "reference/density_system.h"

#include "sph/pressure_update.h"

namespace gsph::reference {

namespace {
using Triplet = Eigen::Triplet<double>;

// Sum over i's neighbours of m_j gradW_ij plus boundary_factor times the boundary's m_b gradW_ib:
// D_ii with factor 1, -G_ii with pairs.boundary_pressure_factor (density_system.h).
Vec3 own_block(const ParticleSet& particles, const sph::StepPairs& pairs, std::size_t i,
               double boundary_factor) {
  const sph::NeighborList& fluid = pairs.neighbors.fluid;
  const sph::NeighborList& boundary = pairs.neighbors.boundary;
  Vec3 sum = Vec3::Zero();
  for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k)
    sum += particles.mass_kg[fluid.indices[k]] * pairs.kernels.fluid_grad_w[k].cast<double>();
  if (!boundary.offsets.empty())
    for (Index k = boundary.offsets[i]; k < boundary.offsets[i + 1]; ++k)
      sum += (boundary_factor * pairs.boundary_mass_kg[boundary.indices[k]]) *
             pairs.kernels.boundary_grad_w[k];
  return sum;
}
}  // namespace

SparseMatrix assemble_pressure_acceleration(const ParticleSet& particles,
                                            const sph::StepPairs& pairs) {
  const std::size_t n = particles.size();
  const sph::NeighborList& fluid = pairs.neighbors.fluid;
  std::vector<Triplet> entries;
  entries.reserve(3 * (n + fluid.indices.size()));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 own = own_block(particles, pairs, i, pairs.boundary_pressure_factor);
    for (int d = 0; d < 3; ++d) entries.emplace_back(3 * i + d, i, -own[d]);
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      const Vec3 g = particles.mass_kg[j] * pairs.kernels.fluid_grad_w[k].cast<double>();
      for (int d = 0; d < 3; ++d) entries.emplace_back(3 * i + d, j, -g[d]);
    }
  }
  SparseMatrix G(3 * n, n);
  G.setFromTriplets(entries.begin(), entries.end());
  return G;
}

SparseMatrix assemble_density_rate(const ParticleSet& particles, const sph::StepPairs& pairs) {
  const std::size_t n = particles.size();
  const sph::NeighborList& fluid = pairs.neighbors.fluid;
  std::vector<Triplet> entries;
  entries.reserve(3 * (n + fluid.indices.size()));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 own = own_block(particles, pairs, i, 1.0);
    for (int d = 0; d < 3; ++d) entries.emplace_back(i, 3 * i + d, own[d]);
    for (Index k = fluid.offsets[i]; k < fluid.offsets[i + 1]; ++k) {
      const Index j = fluid.indices[k];
      const Vec3 g = particles.mass_kg[j] * pairs.kernels.fluid_grad_w[k].cast<double>();
      for (int d = 0; d < 3; ++d) entries.emplace_back(i, 3 * j + d, -g[d]);
    }
  }
  SparseMatrix D(n, 3 * n);
  D.setFromTriplets(entries.begin(), entries.end());
  return D;
}

SparseMatrix assemble_density_system(const ParticleSet& particles, const sph::StepPairs& pairs) {
  const SparseMatrix D = assemble_density_rate(particles, pairs);
  const SparseMatrix G = assemble_pressure_acceleration(particles, pairs);
  return SparseMatrix(D * G);
}

bool has_uniform_masses(const ParticleSet& particles) {
  for (double m : particles.mass_kg)
    if (m != particles.mass_kg.front()) return false;
  return true;
}

bool is_symmetric_system(const ParticleSet& particles, const sph::StepPairs& pairs) {
  return pairs.boundary_pressure_factor == 1.0 && has_uniform_masses(particles);
}

Vector predicted_density_error(const ParticleSet& particles, const sph::StepPairs& pairs,
                               double dt_s, double rest_density_kg_m3) {
  const std::size_t n = particles.size();
  Vector rate(n);
  sph::compute_density_rate(particles, pairs, {rate.data(), n});
  Vector error(n);
  for (std::size_t i = 0; i < n; ++i)  // BK17 Eq. 8
    error[i] = particles.density_kg_m3[i] + dt_s * rate[i] - rest_density_kg_m3;
  return error;
}

Vector apply_density_operator(const ParticleSet& particles, const sph::StepPairs& pairs,
                              std::span<const double> q) {
  const std::size_t n = particles.size();
  ParticleSet field;  // only what the two operators read: positions (size), masses, velocities
  field.position_m = particles.position_m;
  field.mass_kg = particles.mass_kg;
  field.velocity_m_s.assign(n, Vec3::Zero());
  sph::apply_stiffness_to_velocities(field, pairs, q, 1.0);  // v = 0 - (-G q) = G q
  Vector result(n);
  sph::compute_density_rate(field, pairs, {result.data(), n});
  return result;
}

}  // namespace gsph::reference
