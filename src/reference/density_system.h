// The DFSPH constant-density system written out as sparse matrices: the pressure-acceleration
// operator G, the density-rate operator D, the system matrix A = D G and its right-hand side, plus
// the matrix-free product A q built from the solver's own functions (the reference the iterative
// density solve is checked against; Bender & Koschier 2017, Eqs. 7-11).
#pragma once
#include <Eigen/SparseCore>
#include <span>
#include <vector>

#include "core/particle_set.h"
#include "sph/pair_kernels.h"

namespace gsph::reference {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices (CHOLMOD/UMFPACK)
using Vector = Eigen::VectorXd;

// The unknown is the project's stiffness q_i = p_i / rho_i^2 (particles.kappa_density, the value
// solve_density accumulates; pressure_pa = rho_i^2 q_i), in m^5 / (kg s^2).
//
// Pressure acceleration (BK17 Eq. 10 over rho_i; Akinci 2012 mirrored boundary pressure), as
// apply_stiffness_to_velocities applies it:
//   a_i = -sum_j m_j (q_i + q_j) gradW_ij - sum_b m_b q_i gradW_ib  =  (G q)_i,
//   G_ii = -(sum_j m_j gradW_ij + sum_b m_b gradW_ib),   G_ij = -m_j gradW_ij    (3-vectors).
// Rate of density change of a velocity field u (BK17 Eq. 7, static boundary), as
// compute_density_rate evaluates it:
//   (D u)_i = sum_j m_j (u_i - u_j).gradW_ij + sum_b m_b u_i.gradW_ib,
//   D_ii = sum_j m_j gradW_ij + sum_b m_b gradW_ib = -G_ii^T,   D_ij = -m_j gradW_ij^T.
// Since gradW_ji = -gradW_ij, G_ji = m_i gradW_ij, so D_ij = -G_ji^T when m_i = m_j: for uniform
// masses D = -G^T. A velocity change dt G q changes the predicted density rho*_i = rho_i + dt (D v)_i
// by dt^2 (D G q)_i, so rho* = rho0 reads
//   A q = b,   A = D G (= -G^T G for uniform masses: symmetric negative semidefinite),
//   b_i = -(rho_i + dt (D v*)_i - rho0) / dt^2.
// A couples neighbours of neighbours (two-ring stencil). Boundary particles carry no unknown: they
// enter only the own-particle blocks G_ii and D_ii. The diagonal is
//   A_ii = -|sum_j m_j gradW_ij + sum_b m_b gradW_ib|^2 - sum_j m_i m_j |gradW_ij|^2,
// so for uniform masses the DFSPH factor (density_and_factor.h) is exactly factor_i = -1 / A_ii and
// each DFSPH iteration q_i += omega e_i factor_i / dt^2 is a relaxed Jacobi step on A q = b.
// With the mirrored wall pressure (BoundaryPressure::mirrored_hydrostatic) the boundary term of a_i
// carries c = pairs.boundary_pressure_factor = 2 times q_i: G_ii = -(sum_j m_j gradW_ij +
// c sum_b m_b gradW_ib), D is unchanged, so D != -G^T and A = D G is not symmetric (UMFPACK); its
// diagonal and the factor then match with (F + B).(F + c B) in place of |F + B|^2.

// G, [3n][n]: rows 3i..3i+2 are a_i. Entries in neighbour-list order (deterministic).
SparseMatrix assemble_pressure_acceleration(const ParticleSet& particles,
                                            const sph::StepPairs& pairs);

// D, [n][3n].
SparseMatrix assemble_density_rate(const ParticleSet& particles, const sph::StepPairs& pairs);

// A = D G, [n][n]. For uniform masses this equals -G^T G up to round-off (see above).
SparseMatrix assemble_density_system(const ParticleSet& particles, const sph::StepPairs& pairs);

// True when every fluid particle has the same mass (then A = -G^T G is symmetric).
bool has_uniform_masses(const ParticleSet& particles);

// True when A = D G equals -G^T G (uniform masses, wall pressure term carried once): CHOLMOD's case.
bool is_symmetric_system(const ParticleSet& particles, const sph::StepPairs& pairs);

// Signed predicted density error e_i = rho_i + dt (D v)_i - rho0 for the current velocities, in
// kg/m^3; b = -e / dt^2.
Vector predicted_density_error(const ParticleSet& particles, const sph::StepPairs& pairs,
                               double dt_s, double rest_density_kg_m3);

// The matrix-free product (A q)_i, computed with the DFSPH solver's own functions
// (apply_stiffness_to_velocities from zero velocity with scale 1 gives G q, compute_density_rate
// of that field gives D G q). Reads positions and masses of `particles` only.
Vector apply_density_operator(const ParticleSet& particles, const sph::StepPairs& pairs,
                              std::span<const double> q);

}  // namespace gsph::reference
