// The field list of ParticleSet: each per-particle field once, with the name the output files use,
// its unit and where it goes (docs/design.md#particle-fields).
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/particle_set.h"

namespace gsph {

// How the outputs see one per-particle field of ParticleSet (visit_particle_fields).
struct ParticleField {
  // The dataset in the archive's checkpoint and frames and the array in the VTK files; the archive
  // stores a Vec3 field as name_0..2 and a Mat3 field as name_0..8 (row-major).
  const char* name;
  const char* unit;                 // SI; "1" for a dimensionless number, "" for a label
  std::size_t per_particle = 1;     // values per particle (SH: 3 (degree + 1)^2)
  bool in_frames = false;           // a dataset of every archive frame (H5Part, docs/design.md#h5part)
  bool in_vtk = false;              // a point array of the .vtp frames
  bool coordinates = false;         // the positions: frames write them as x y z, VTK as the points
  bool optional = false;            // may be empty for the whole set: resize keeps it empty and
                                    // the checkpoint leaves it out
  bool fill_with_index = false;     // resize gives new entries their index (instead of the fill)
};

// Lists every per-particle field of ParticleSet once, in the order of the VTK arrays. resize,
// permute, append_from, the run archive's checkpoint and frames and the VTK frames all run over
// this list, so a new field is one line here. The checkpoint holds every field (it continues a run
// bitwise); in_frames / in_vtk say which ones the archive frames and the VTK files show.
// v(const ParticleField& field, std::vector<T> ParticleSet::* member, const T& fill)
template <class V>
void visit_particle_fields(const ParticleSet& p, V&& v) {
  const Vec3 zero3 = Vec3::Zero();
  const Mat3 identity = Mat3::Identity();
  const std::size_t sh_per_particle = 3 * static_cast<std::size_t>(p.sh_coefficients_per_channel());
  using P = ParticleSet;
  v(ParticleField{.name = "position", .unit = "m", .in_frames = true, .in_vtk = true,
                  .coordinates = true},
    &P::position_m, zero3);
  v(ParticleField{.name = "velocity", .unit = "m/s", .in_frames = true, .in_vtk = true},
    &P::velocity_m_s, zero3);
  v(ParticleField{.name = "mass", .unit = "kg"}, &P::mass_kg, 0.0);
  v(ParticleField{.name = "density", .unit = "kg/m^3", .in_frames = true, .in_vtk = true},
    &P::density_kg_m3, 0.0);
  v(ParticleField{.name = "pressure", .unit = "Pa", .in_frames = true, .in_vtk = true},
    &P::pressure_pa, 0.0);
  v(ParticleField{.name = "kappa_density", .unit = "Pa m^6/kg^2"}, &P::kappa_density, 0.0);
  v(ParticleField{.name = "kappa_divergence", .unit = "Pa m^6/kg^2"}, &P::kappa_divergence, 0.0);
  v(ParticleField{.name = "id", .unit = "", .in_frames = true, .in_vtk = true,
                  .fill_with_index = true},
    &P::id, Index{0});
  v(ParticleField{.name = "opacity", .unit = "1", .in_frames = true, .in_vtk = true},
    &P::opacity, 1.0);
  // Not in the frames or VTK as coefficients: VTK shows their view-independent colour instead.
  v(ParticleField{.name = "sh_coefficients", .unit = "1", .per_particle = sh_per_particle},
    &P::sh_coefficients, 0.0f);
  v(ParticleField{.name = "covariance", .unit = "m^2", .in_frames = true, .in_vtk = true},
    &P::covariance_m2, identity);
  v(ParticleField{.name = "deformation", .unit = "1", .optional = true}, &P::deformation, identity);
  v(ParticleField{.name = "seeded", .unit = "", .in_vtk = true}, &P::seeded, std::uint8_t{0});
}

}  // namespace gsph
