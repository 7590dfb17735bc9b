// Writes a small VTK series and run archive (3 frames of a known particle set) into the directory
// given as argv[1], for the tests that open our output in the real ParaView client.
#include <iostream>

#include "io/run_archive.h"
#include "io/vtk_series.h"
#include "validation/io/sample_particles.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_sample_output DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  gsph::ParticleSet p = gsph::testing_support::sample_particles(1000, 0, 9);
  gsph::io::VtkSeries series(dir + "/vtk", "fluid");
  gsph::io::RunArchive archive(dir, {"{}", "sample", "sample"});
  const double times[] = {0.0, 0.125, 0.25};
  for (int k = 0; k < 3; ++k) {
    series.write_frame(p, {times[k], 10L * k, "sample", 1000});
    gsph::io::Table stats{{"step", "time_s"}, {{double(10 * k), times[k]}}};
    archive.add_frame(times[k], 10L * k, p, stats, {}, {p, times[k], 10L * k, k + 1, {}});
    for (auto& x : p.position_m) x.y() -= 0.1;  // the block falls by 0.1 per frame
  }
  return 0;
}
