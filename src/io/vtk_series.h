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

// Writes static points (boundary particles) with one scalar array per (name, values) pair.
void write_points_vtp(const std::string& path, const std::vector<Vec3>& positions,
                      const std::vector<std::pair<std::string, std::vector<double>>>& scalars);

// A time series of .vtp files in a directory, indexed by a .pvd collection.
class VtkSeries {
 public:
  // dir: where the files go (created); name: file stem ("fluid" -> fluid_000000.vtp, fluid.pvd).
  VtkSeries(std::string dir, std::string name);
  // Re-reads the entries of an existing .pvd in dir (for a resumed run); none if it is absent.
  static VtkSeries reopen(std::string dir, std::string name);

  void write_frame(const ParticleSet& particles, const VtkFrameMeta& meta);
  // Adds an already written file (relative to dir) at time_s, e.g. a static boundary for all times.
  void add_existing(double time_s, const std::string& file);
  // Keeps only the frames with time <= time_s (a resumed run continues after them).
  void keep_frames_until(double time_s);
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
