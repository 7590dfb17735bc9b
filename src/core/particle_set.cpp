#include "core/particle_set.h"

#include <numeric>

#include "core/errors.h"

namespace gsph {

namespace {

template <class T>
void permute_field(std::vector<T>& field, std::span<const Index> order, std::vector<T>& scratch) {
  if (field.empty()) return;  // optional fields may be absent
  scratch.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = field[order[i]];
  field.swap(scratch);
}

void permute_blocks(std::vector<float>& field, std::size_t block, std::span<const Index> order) {
  if (field.empty() || block == 0) return;
  std::vector<float> out(field.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    std::copy_n(field.begin() + order[i] * block, block, out.begin() + i * block);
  field.swap(out);
}

}  // namespace

void ParticleSet::resize(std::size_t n) {
  const std::size_t old = size();
  position_m.resize(n, Vec3::Zero());
  velocity_m_s.resize(n, Vec3::Zero());
  mass_kg.resize(n, 0.0);
  density_kg_m3.resize(n, 0.0);
  pressure_pa.resize(n, 0.0);
  kappa_density.resize(n, 0.0);
  kappa_divergence.resize(n, 0.0);
  covariance_m2.resize(n, Mat3::Identity());
  opacity.resize(n, 1.0);
  sh_coefficients.resize(n * 3 * sh_coefficients_per_channel(), 0.0f);
  if (!deformation.empty()) deformation.resize(n, Mat3::Identity());
  id.resize(n);
  for (std::size_t i = old; i < n; ++i) id[i] = static_cast<Index>(i);
  seeded.resize(n, 0);
}

void ParticleSet::permute(std::span<const Index> order) {
  GSPH_CHECK(order.size() == size(), "permutation length must equal the particle count");
  std::vector<Vec3> v3;
  permute_field(position_m, order, v3);
  permute_field(velocity_m_s, order, v3);
  std::vector<double> d;
  permute_field(mass_kg, order, d);
  permute_field(density_kg_m3, order, d);
  permute_field(pressure_pa, order, d);
  permute_field(kappa_density, order, d);
  permute_field(kappa_divergence, order, d);
  permute_field(opacity, order, d);
  std::vector<Mat3> m3;
  permute_field(covariance_m2, order, m3);
  permute_field(deformation, order, m3);
  std::vector<Index> ids;
  permute_field(id, order, ids);
  std::vector<std::uint8_t> flags;
  permute_field(seeded, order, flags);
  permute_blocks(sh_coefficients, 3 * static_cast<std::size_t>(sh_coefficients_per_channel()),
                 order);
}

void ParticleSet::append_from(const ParticleSet& other, std::size_t i) {
  GSPH_CHECK(other.sh_degree == sh_degree, "append_from needs equal SH degrees");
  position_m.push_back(other.position_m[i]);
  velocity_m_s.push_back(other.velocity_m_s[i]);
  mass_kg.push_back(other.mass_kg[i]);
  density_kg_m3.push_back(other.density_kg_m3[i]);
  pressure_pa.push_back(other.pressure_pa[i]);
  kappa_density.push_back(other.kappa_density[i]);
  kappa_divergence.push_back(other.kappa_divergence[i]);
  covariance_m2.push_back(other.covariance_m2[i]);
  opacity.push_back(other.opacity[i]);
  const std::size_t block = 3 * static_cast<std::size_t>(sh_coefficients_per_channel());
  sh_coefficients.insert(sh_coefficients.end(), other.sh_coefficients.begin() + i * block,
                         other.sh_coefficients.begin() + (i + 1) * block);
  if (!deformation.empty() || !other.deformation.empty()) {
    deformation.resize(size() - 1, Mat3::Identity());
    deformation.push_back(other.deformation.empty() ? Mat3::Identity() : other.deformation[i]);
  }
  id.push_back(other.id[i]);
  seeded.push_back(other.seeded[i]);
}

double total_mass_kg(const ParticleSet& particles) {
  return std::accumulate(particles.mass_kg.begin(), particles.mass_kg.end(), 0.0);
}

Vec3 centre_of_mass_m(const ParticleSet& particles) {
  Vec3 weighted = Vec3::Zero();
  for (std::size_t i = 0; i < particles.size(); ++i)
    weighted += particles.mass_kg[i] * particles.position_m[i];
  return weighted / total_mass_kg(particles);
}

}  // namespace gsph
