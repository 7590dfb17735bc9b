#include "core/particle_set.h"

#include <algorithm>
#include <numeric>
#include <type_traits>

#include "core/errors.h"
#include "core/particle_set_fields.h"

namespace gsph {

namespace {

// new block i = old block order[i], blocks of `block` values (one per particle).
template <class T>
void permute_blocks(std::vector<T>& values, std::size_t block, std::span<const Index> order) {
  std::vector<T> out(values.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    std::copy_n(values.begin() + order[i] * block, block, out.begin() + i * block);
  values.swap(out);
}

}  // namespace

void ParticleSet::resize(std::size_t n) {
  const std::size_t old = size();
  visit_particle_fields(*this, [&](const ParticleField& field, auto member, const auto& fill) {
    auto& values = this->*member;
    if (field.optional && values.empty()) return;
    values.resize(n * field.per_particle, fill);
    using T = std::remove_cvref_t<decltype(fill)>;
    if constexpr (std::is_integral_v<T>) {
      if (field.fill_with_index)
        for (std::size_t i = old; i < n; ++i) values[i] = static_cast<T>(i);
    }
  });
}

void ParticleSet::permute(std::span<const Index> order) {
  GSPH_CHECK(order.size() == size(), "permutation length must equal the particle count");
  visit_particle_fields(*this, [&](const ParticleField& field, auto member, const auto&) {
    auto& values = this->*member;
    if (values.empty() || field.per_particle == 0) return;  // an optional field may be absent
    permute_blocks(values, field.per_particle, order);
  });
}

void ParticleSet::append_from(const ParticleSet& other, std::size_t i) {
  GSPH_CHECK(other.sh_degree == sh_degree, "append_from needs equal SH degrees");
  const std::size_t old = size();
  visit_particle_fields(*this, [&](const ParticleField& field, auto member, const auto& fill) {
    auto& to = this->*member;
    const auto& from = other.*member;
    const std::size_t block = field.per_particle;
    if (field.optional) {
      if (to.empty() && from.empty()) return;
      to.resize(old * block, fill);  // present in one set only: the other's particles get the fill
      if (from.empty()) {
        to.resize((old + 1) * block, fill);
        return;
      }
    }
    // push_back, not a range insert: `other` may be this set.
    for (std::size_t k = 0; k < block; ++k) to.push_back(from[i * block + k]);
  });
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
