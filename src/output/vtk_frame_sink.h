// The VTK output of `gsph run` as a frame sink: DIR/vtk/series.pvd with one .vtp per frame (the
// fluid's Gaussians), and DIR/vtk/boundary.pvd with the static boundary particles (one file, shown
// at every time).
#pragma once
#include <memory>
#include <string>

#include "io/vtk_series.h"
#include "sim/frame_sink.h"

namespace gsph::output {

class VtkFrameSink : public sim::FrameSink {
 public:
  // A resumed run (RunInfo::resume_time_s >= 0) continues the series after the checkpoint.
  VtkFrameSink(std::string case_name, double rest_density_kg_m3);

  void begin(const sim::RunInfo& info) override;
  const char* name() const override { return "vtk"; }
  void write_frame(const sim::FrameInfo& frame, const ParticleSet& fluid,
                   const sph::BoundaryParticles* boundary) override;

 private:
  std::string case_name_;
  double rest_density_kg_m3_;
  double resume_time_s_ = -1;
  std::string dir_;
  std::unique_ptr<io::VtkSeries> fluid_;
  bool boundary_written_ = false;
};

}  // namespace gsph::output
