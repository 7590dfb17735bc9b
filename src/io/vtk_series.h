// ParaView output through VTK: one .vtp per frame (vtkXMLPolyDataWriter, appended raw binary, zlib)
// with vertex cells and the particle fields, and a .pvd collection with the simulated times.
// The .pvd is rewritten (atomically) after every frame, so a killed run leaves a valid series.
#pragma once
#include <string>
#include <vector>

#include "core/particle_set.h"

namespace gsph::io {

struct VtkFrameMeta {
  double time_s = 0;
  long step = 0;
  std::string case_name;
  double rest_density_kg_m3 = 1000;
};

// Writes `particles` as a .vtp file at `path` (atomically). Point arrays: velocity, density,
// pressure, density_error, id, opacity, colour, covariance (9, the active tensor), covariance_sqrt
// (9), scale_axis_0..2 (3 each), seeded. Field data: time, step, case_name.
void write_vtp(const std::string& path, const ParticleSet& particles, const VtkFrameMeta& meta);

// A time series of .vtp files in a directory, indexed by a .pvd collection.
class VtkSeries {
 public:
  // dir: where the files go (created); name: file stem ("fluid" -> fluid_000000.vtp, fluid.pvd).
  VtkSeries(std::string dir, std::string name);

  void write_frame(const ParticleSet& particles, const VtkFrameMeta& meta);
  const std::string& pvd_path() const { return pvd_path_; }
  std::size_t frame_count() const { return entries_.size(); }

 private:
  void write_pvd() const;

  std::string dir_;
  std::string name_;
  std::string pvd_path_;
  struct Entry {
    double time_s;
    std::string file;  // relative to dir_
  };
  std::vector<Entry> entries_;
};

}  // namespace gsph::io
