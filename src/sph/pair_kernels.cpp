#include "sph/pair_kernels.h"

#include "core/discarding_resize.h"
#include "core/errors.h"

namespace gsph::sph {

namespace {
// Boundary pairs: W and grad W per pair, both read by the solvers.
void fill_boundary_pairs(const NeighborList& list, const Kernel& kernel,
                         std::span<const Vec3> queries, std::span<const Vec3> points,
                         std::vector<double>& w, std::vector<Vec3>& grad_w) {
  resize_discarding(w, list.indices.size());
  resize_discarding(grad_w, list.indices.size());
  const std::size_t n = list.query_count();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x_i = queries[i];
    for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const Vec3 r_ij = x_i - points[list.indices[k]];
      const Kernel::PairTerms terms = kernel.pair_terms(r_ij.norm());
      w[k] = terms.value;
      grad_w[k] = terms.gradient_over_distance * r_ij;
    }
  }
}

// Fluid pairs: the (rounded) gradient per pair, and per particle the sums the densities and
// factors take over its pairs, from the same distance and the same rounded gradient, in list
// order, so they equal the sums of a separate pass over the table bitwise.
void fill_fluid_pairs(const NeighborList& list, const Kernel& kernel,
                      std::span<const Vec3> positions, std::span<const double> mass_kg,
                      std::vector<PairGradient>& grad_w, std::vector<FluidPairSums>& sums) {
  resize_discarding(grad_w, list.indices.size());
  const std::size_t n = list.query_count();
  sums.resize(n);
  const double w0 = kernel.value_at_zero();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x_i = positions[i];
    double density = mass_kg[i] * w0;
    Vec3 mass_grad_sum = Vec3::Zero();
    double mass_grad_squares = 0;
    for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const Index j = list.indices[k];
      const Vec3 r_ij = x_i - positions[j];
      const Kernel::PairTerms terms = kernel.pair_terms(r_ij.norm());
      grad_w[k] = (terms.gradient_over_distance * r_ij).cast<PairGradient::Scalar>();
      const double m_j = mass_kg[j];
      density += m_j * terms.value;
      const Vec3 mass_grad = m_j * stored_gradient(grad_w[k]);
      mass_grad_sum += mass_grad;
      mass_grad_squares += mass_grad.squaredNorm();
    }
    sums[i] = {density, mass_grad_sum, mass_grad_squares};
  }
}
}  // namespace

void compute_pair_kernels(PairKernels& pairs, const Kernel& kernel,
                          std::span<const Vec3> fluid_positions_m,
                          std::span<const double> fluid_mass_kg,
                          std::span<const Vec3> boundary_positions_m, const Neighborhood& neighbors) {
  GSPH_CHECK(fluid_mass_kg.size() == fluid_positions_m.size(), "one mass per fluid particle");
  fill_fluid_pairs(neighbors.fluid, kernel, fluid_positions_m, fluid_mass_kg, pairs.fluid_grad_w,
                   pairs.fluid_sums);
  fill_boundary_pairs(neighbors.boundary, kernel, fluid_positions_m, boundary_positions_m,
                      pairs.boundary_w, pairs.boundary_grad_w);
}

}  // namespace gsph::sph
