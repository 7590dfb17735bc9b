#include "output/vtk_frame_sink.h"

#include <filesystem>

namespace gsph::output {

VtkFrameSink::VtkFrameSink(std::string case_name, double rest_density_kg_m3)
    : case_name_(std::move(case_name)), rest_density_kg_m3_(rest_density_kg_m3) {}

void VtkFrameSink::begin(const sim::RunInfo& info) {
  dir_ = info.run_dir + "/vtk";
  resume_time_s_ = info.resume_time_s;
  if (resume_time_s_ >= 0) {
    fluid_ = std::make_unique<io::VtkSeries>(io::VtkSeries::reopen(dir_, "series"));
    fluid_->keep_frames_until(resume_time_s_);
    boundary_written_ = std::filesystem::exists(dir_ + "/boundary.pvd");
  } else {
    fluid_ = std::make_unique<io::VtkSeries>(dir_, "series");
  }
}

void VtkFrameSink::write_frame(const sim::FrameInfo& frame, const ParticleSet& fluid,
                               const sph::BoundaryParticles* boundary) {
  fluid_->write_frame(fluid, {frame.time_s, frame.step, case_name_, rest_density_kg_m3_});
  if (boundary != nullptr && !boundary_written_) {
    io::write_points_vtp(dir_ + "/boundary.vtp", boundary->position_m,
                         {{"volume", boundary->volume_m3}, {"mass", boundary->mass_kg}});
    io::VtkSeries series(dir_, "boundary");
    series.add_existing(frame.time_s, "boundary.vtp");
    boundary_written_ = true;
  }
}

}  // namespace gsph::output
