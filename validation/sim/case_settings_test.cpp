// Pins the physics part of the case file (sim/case_settings.h): shipped cases load, the effective
// case round-trips, and bad input is refused with an InputError naming the file and the field.
#include "sim/case_settings.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "io/case_reader.h"
#include "sim/initial_state.h"
#include "sim/simulation.h"
#include "validation/case_files.h"

namespace gsph::sim {
namespace {

std::string error_of(const nlohmann::json& root) {
  try {
    read_case(root, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseSettings, ShippedCasesLoad) {
  for (const char* name : {"default", "dam_break", "hydrostatic", "free_fall", "momentum",
                           "convergence", "viscous_shear_wave", "paper"})
    EXPECT_NO_THROW(validation::load_shipped_case(name)) << name;
}

TEST(CaseSettings, EffectiveCaseRoundTrips) {
  const nlohmann::json effective = io::write_settings(validation::load_shipped_case("dam_break"));
  const CaseSettings again = read_case(effective, "case.json");
  EXPECT_EQ(io::write_settings(again), effective);
}

// The physics reader knows only the physics sections: output and render are read above sim.
TEST(CaseSettings, OutputAndRenderAreNotPhysicsKeys) {
  EXPECT_NE(error_of({{"render", {{"enabled", true}}}}).find("allowed"), std::string::npos);
  EXPECT_NE(error_of({{"output", {{"frame_interval_s", 0.1}}}}).find("allowed"), std::string::npos);
}

TEST(CaseSettings, UnknownKeyAndBadValuesAreInputErrors) {
  EXPECT_NE(error_of({{"solver", {{"density", {{"max_eror_percent", 1}}}}}}).find("allowed"),
            std::string::npos);
  EXPECT_NE(error_of({{"fluid", {{"particle_radius_m", -1}}}}).find("fluid.particle_radius_m"),
            std::string::npos);
  // A block outside the container.
  const nlohmann::json outside = {
      {"boundary", {{"model", "akinci2012"}, {"box_min_m", {0, 0, 0}}, {"box_max_m", {1, 1, 1}}}},
      {"fluid_blocks", {{{"min_m", {0.5, 0.5, 0.5}}, {"max_m", {1.5, 0.9, 0.9}}}}}};
  EXPECT_NE(error_of(outside).find("fluid_blocks[0]"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("JSON object"), std::string::npos);
}

// The density a particle in the middle of a 10^3 lattice starts at, and its mass.
struct Start {
  double mass_kg, density_kg_m3;
};
Start lattice_start(double volume_factor) {
  const nlohmann::json root = {
      {"fluid", {{"particle_radius_m", 0.01}, {"particle_volume_factor", volume_factor}}},
      {"fluid_blocks", {{{"min_m", {0, 0, 0}}, {"max_m", {0.2, 0.2, 0.2}}}}}};
  Simulation simulation(read_case(root, "test.json"));
  simulation.compute_current_geometry();
  const ParticleSet& fluid = simulation.fluid();
  Index middle = 0;  // nearest to the block's centre
  for (std::size_t i = 0; i < fluid.size(); ++i)
    if ((fluid.position_m[i] - Vec3::Constant(0.1)).norm() <
        (fluid.position_m[middle] - Vec3::Constant(0.1)).norm())
      middle = static_cast<Index>(i);
  return {fluid.mass_kg[middle], fluid.density_kg_m3[middle]};
}

// The reference implementation's particle volume 0.8 (2r)^3 (fluid.particle_volume_factor): a
// lattice of spacing 2r starts at 0.8 rho0. The summation density of the lattice is rho0 to the
// lattice sum of W (2r)^3 at h = 4r, 1 - 2.8e-5 (docs/validation.md#kernel-moments): 1e-4.
TEST(CaseSettings, ParticleVolumeFactorScalesTheMassAndTheStartingDensity) {
  const double rho0 = 1000, spacing = 2 * 0.01;
  const Start full = lattice_start(1.0);
  // The default is bitwise the factor-free mass, rho0 (2r)^3 in gaussian::LatticeFluid's order.
  EXPECT_EQ(full.mass_kg, rho0 * spacing * spacing * spacing);
  EXPECT_NEAR(full.density_kg_m3 / rho0, 1.0, 1e-4);
  const Start reference = lattice_start(0.8);
  EXPECT_DOUBLE_EQ(reference.mass_kg, 0.8 * rho0 * spacing * spacing * spacing);
  EXPECT_NEAR(reference.density_kg_m3 / rho0, 0.8, 1e-4);
  EXPECT_NE(error_of({{"fluid", {{"particle_volume_factor", 1.2}}}}).find("particle_volume_factor"),
            std::string::npos);
}

}  // namespace
}  // namespace gsph::sim
