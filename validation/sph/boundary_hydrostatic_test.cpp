// Pins the mirrored hydrostatic wall pressure (BoundaryPressure::mirrored_hydrostatic,
// sph/boundary_hydrostatic.h): on a fluid lattice carrying the hydrostatic pressure, a particle of
// the first layer above the floor feels the net force of an interior particle, which the
// published single wall term does not give; and the DFSPH factor still inverts the own-particle
// density response when the wall term carries 2 q_i.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/boundary_akinci2012.h"
#include "sph/boundary_hydrostatic.h"
#include "sph/density_and_factor.h"
#include "sph/pair_kernels.h"
#include "sph/pressure_update.h"
#include "validation/sph/own_density_response.h"

namespace gsph::sph {
namespace {

constexpr double kR = 0.005;
constexpr double kRho0 = 1000;
constexpr int kPerAxis = 8;  // lattice points per axis: the box is 8 spacings wide
const Vec3 kGravity(0, 0, -9.81);

// A closed container filled with a lattice of spacing 2r, walls with full-lattice volumes (they
// continue the lattice, boundary_akinci2012.h), gap 0.
struct Container {
  ParticleSet fluid;
  BoundaryParticles walls;
  Neighborhood neighbors;
  PairKernels pairs;
  std::vector<double> factor;
  double boundary_pressure_factor = 1;
  StepPairs step_pairs() const {
    return {neighbors, pairs, walls.mass_kg, boundary_pressure_factor};
  }
};

std::size_t index_of(int a, int b, int c) { return a + kPerAxis * (b + kPerAxis * c); }

Container make_container(BoundaryPressure pressure) {
  const Kernel kernel(KernelType::cubic_spline, 4 * kR);
  Container c;
  c.boundary_pressure_factor = pressure == BoundaryPressure::mirrored_hydrostatic ? 2.0 : 1.0;
  AkinciBoundarySettings settings;
  settings.wall_gap_spacings = 0;
  sample_container_walls(c.walls, Vec3::Zero(), Vec3::Constant(kPerAxis * 2 * kR), kR, settings);
  finalize_boundary(c.walls, kernel, kRho0, BoundaryVolume::full_lattice, kR);
  c.fluid.resize(kPerAxis * kPerAxis * kPerAxis);
  for (int z = 0; z < kPerAxis; ++z)
    for (int y = 0; y < kPerAxis; ++y)
      for (int x = 0; x < kPerAxis; ++x) {
        c.fluid.position_m[index_of(x, y, z)] = kR * Vec3(1 + 2 * x, 1 + 2 * y, 1 + 2 * z);
        c.fluid.mass_kg[index_of(x, y, z)] = kRho0 * std::pow(2 * kR, 3);
      }
  update_neighbors(c.neighbors, c.fluid.position_m, &c.walls.grid, c.walls.position_m,
                   kernel.support_radius_m());
  compute_pair_kernels(c.pairs, kernel, c.fluid.position_m, c.fluid.mass_kg, c.walls.position_m,
                       c.neighbors);
  compute_density_and_factor(c.fluid, c.step_pairs(), c.factor);
  return c;
}

// q_i = p_i / rho_i^2 of p = rho0 |g| (H - z), H the lid.
std::vector<double> hydrostatic_stiffness(const Container& c) {
  const double lid = kPerAxis * 2 * kR;
  std::vector<double> q(c.fluid.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = kRho0 * kGravity.norm() * (lid - c.fluid.position_m[i].z()) /
           (c.fluid.density_kg_m3[i] * c.fluid.density_kg_m3[i]);
  return q;
}

struct NetAcceleration {
  Vec3 floor_particle, interior_particle;
  double term_magnitude = 0;  // sum of |pair term| on the floor particle, m/s^2
};

// Pressure acceleration of the hydrostatic field (the velocity change of scale 1 from rest), plus
// the wall's hydrostatic part when mirrored, plus gravity; for a particle of the first layer over
// the floor and one in the middle, both more than h from the side walls.
NetAcceleration net_accelerations(BoundaryPressure pressure) {
  Container c = make_container(pressure);
  const StepPairs pairs = c.step_pairs();
  const std::vector<double> q = hydrostatic_stiffness(c);
  std::vector<Vec3> accel(c.fluid.size(), kGravity);
  if (pressure == BoundaryPressure::mirrored_hydrostatic)
    add_wall_hydrostatic_accelerations(c.fluid, pairs, c.walls.position_m, kGravity, accel);
  for (Vec3& v : c.fluid.velocity_m_s) v = Vec3::Zero();
  apply_stiffness_to_velocities(c.fluid, pairs, q, 1.0);
  NetAcceleration net;
  const std::size_t floor = index_of(4, 4, 0), interior = index_of(4, 4, 4);
  net.floor_particle = accel[floor] + c.fluid.velocity_m_s[floor];
  net.interior_particle = accel[interior] + c.fluid.velocity_m_s[interior];
  const NeighborList& fluid = c.neighbors.fluid;
  const NeighborList& boundary = c.neighbors.boundary;
  for (Index k = fluid.offsets[floor]; k < fluid.offsets[floor + 1]; ++k)
    net.term_magnitude += c.fluid.mass_kg[fluid.indices[k]] * (q[floor] + q[fluid.indices[k]]) *
                          c.pairs.fluid_grad_w[k].cast<double>().norm();
  const double rho = c.fluid.density_kg_m3[floor];
  for (Index k = boundary.offsets[floor]; k < boundary.offsets[floor + 1]; ++k) {
    const Index b = boundary.indices[k];
    const double height = std::abs(kGravity.dot(c.walls.position_m[b] - c.fluid.position_m[floor]));
    net.term_magnitude += c.walls.mass_kg[b] * (2 * q[floor] + height / rho) *
                          c.pairs.boundary_grad_w[k].norm();
  }
  return net;
}

TEST(MirroredWallPressure, FloorLayerFeelsTheInteriorNetForce) {
  const NetAcceleration mirrored = net_accelerations(BoundaryPressure::mirrored_hydrostatic);
  // The walls are the lattice continued, with masses rho0 (2r)^3 / S instead of rho0 (2r)^3 and
  // pressures p_i + rho_i |g| dz instead of p_i + rho0 |g| dz; densities lie within 1 - S of rho0
  // (S = 1 - 2.7534e-5, the lattice sum, dfsph_test). Each pair term is therefore off by at most
  // about 3 (1 - S) = 8.3e-5 of itself: 1e-4 of the summed term magnitudes bounds the difference.
  const double bound = 1e-4 * mirrored.term_magnitude;
  EXPECT_LT((mirrored.floor_particle - mirrored.interior_particle).norm(), bound)
      << "floor " << mirrored.floor_particle.transpose() << ", interior "
      << mirrored.interior_particle.transpose();
  // (The interior particle is not at rest: its net acceleration, 0.2 m/s^2 upwards, is the
  // lattice's error of the SPH gradient of a linear field at h = 2 spacings. The floor particle
  // must carry the same error, as if the lattice went on, not cancel it.)
  // The published wall term (p_i once) leaves the floor layer short of about half its wall
  // support: this check fails it by far more than the bound.
  const NetAcceleration own = net_accelerations(BoundaryPressure::own);
  EXPECT_GT((own.floor_particle - own.interior_particle).norm(), 100 * bound)
      << "floor " << own.floor_particle.transpose() << ", interior "
      << own.interior_particle.transpose();
}

TEST(MirroredWallPressure, FactorInvertsTheOwnParticleDensityResponse) {
  Container c = make_container(BoundaryPressure::mirrored_hydrostatic);
  const StepPairs pairs = c.step_pairs();
  const double dt = 1e-3;
  // A corner, a floor particle, a wall-face particle, an interior one.
  for (std::size_t i : {index_of(0, 0, 0), index_of(4, 4, 0), index_of(0, 4, 4), index_of(4, 4, 4)}) {
    // As DfsphFactor.InvertsTheOwnParticleDensityResponse: exact in exact arithmetic, 1e-9
    // relative covers the round-off of the sums.
    EXPECT_NEAR(own_density_response_times_factor(c.fluid, pairs, c.factor, i, dt), 1.0, 1e-9) << i;
  }
}

}  // namespace
}  // namespace gsph::sph
