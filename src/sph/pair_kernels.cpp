#include "sph/pair_kernels.h"

#include "core/discarding_resize.h"

namespace gsph::sph {

namespace {
// grad W (and W if `w` is given) of every pair from one distance per pair (Kernel::value and
// Kernel::gradient would each take the norm): grad_i W = dW/dr(q) / r * r_ij, zero at r = 0 and
// beyond the support, exactly as Kernel::gradient computes it.
template <class Gradient>
void fill_pairs(const NeighborList& list, const Kernel& kernel, std::span<const Vec3> queries,
                std::span<const Vec3> points, std::vector<double>* w, std::vector<Gradient>& grad_w) {
  if (w != nullptr) resize_discarding(*w, list.indices.size());
  resize_discarding(grad_w, list.indices.size());
  const std::size_t n = list.query_count();
  const double h = kernel.support_radius_m();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x_i = queries[i];
    for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const Vec3 r_ij = x_i - points[list.indices[k]];
      const double r = r_ij.norm();
      const double q = r / h;
      if (w != nullptr) (*w)[k] = kernel.value(r);
      const Vec3 g =
          (q >= 1.0 || r <= 1e-12 * h) ? Vec3::Zero() : Vec3((kernel.derivative(q) / r) * r_ij);
      grad_w[k] = g.cast<typename Gradient::Scalar>();
    }
  }
}
}  // namespace

void compute_pair_kernels(PairKernels& pairs, const Kernel& kernel,
                          std::span<const Vec3> fluid_positions_m,
                          std::span<const Vec3> boundary_positions_m, const Neighborhood& neighbors) {
  fill_pairs(neighbors.fluid, kernel, fluid_positions_m, fluid_positions_m, nullptr,
             pairs.fluid_grad_w);
  fill_pairs(neighbors.boundary, kernel, fluid_positions_m, boundary_positions_m, &pairs.boundary_w,
             pairs.boundary_grad_w);
}

}  // namespace gsph::sph
