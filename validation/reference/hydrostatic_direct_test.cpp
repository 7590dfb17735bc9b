// docs/validation.md#hydrostatic_direct_test: the hydrostatic case (cases/hydrostatic.json) passes
// with solver.pressure = "direct", the DFSPH density solve replaced by the SuiteSparse solve with
// an active-set loop. Limits are those of run_hydrostatic (validation/cases/hydrostatic.cpp), with
// their sources. Label long (not in scripts/test.sh): 39 min on one thread with OpenBLAS. The end
// speed samples the creep of whichever packing the chaotic rearrangement ends in: 7.7e-4 m/s with
// OpenBLAS, 2.8e-3 m/s (over the limit) with the reference BLAS (README "Status");
// settled_column_direct_test is the comparison of the two solvers that chaos does not blur.
#include <gtest/gtest.h>

#include <iostream>

#include "validation/cases/case_files.h"
#include "validation/cases/hydrostatic.h"

namespace gsph::validation {
namespace {

TEST(HydrostaticDirect, PassesWithDirectPressureSolve) {
  const HydrostaticMetrics m = measure_hydrostatic({"solver.pressure=direct"}, "");
  std::cout << "pressure_l2_error_percent " << m.pressure_l2_error_percent
            << "\nfinal_density_error_percent " << m.final_density_error_percent
            << "\nheight_change_percent " << m.height_change_percent
            << "\nlate_to_early_kinetic_energy " << m.late_to_early_kinetic_energy
            << "\nfinal_max_speed_m_s " << m.final_max_speed_m_s << " (limit " << m.speed_limit_m_s
            << ")\n";
  // The limits of the hydrostatic case, docs/validation.md#hydrostatic.
  EXPECT_LE(m.pressure_l2_error_percent, 2.0);  // relative L2 <= 2 %
  // The case's iterative tolerance: the direct solve reaches round-off, far below.
  EXPECT_LE(m.final_density_error_percent,
            load_shipped_case("hydrostatic").solver.density.max_density_error_percent);
  EXPECT_LE(m.height_change_percent, 1.0);          // volume change <= 1 %
  EXPECT_LE(m.late_to_early_kinetic_energy, 1.0);   // kinetic energy decays
  EXPECT_LE(m.final_max_speed_m_s, m.speed_limit_m_s);  // <= 1e-3 sqrt(|g| H)
}

}  // namespace
}  // namespace gsph::validation

