// `gsph info FILE`: a summary of a 3DGS .ply (count, SH degree, bounds, opacity and scale ranges)
// or of a run archive run.h5. The kind is told by the file's first bytes, then by its extension.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "io/ply_reader.h"

namespace gsph::app {

struct InfoOptions {
  std::string file;
  bool case_reference = false;  // print every case-file key (Markdown) instead of a file summary
};

enum class InfoFileKind { ply, run_archive };

// "ply\n" or the HDF5 signature at the start; else the extension (.ply, .h5/.hdf5); else InputError.
InfoFileKind detect_info_file_kind(const std::string& path);

// Ranges over the Gaussians kept by the reader, both as stored and activated.
struct PlySummary {
  std::uint64_t vertices_in_file = 0;
  std::size_t gaussians = 0;
  std::size_t dropped_non_finite = 0;
  std::size_t dropped_zero_rotation = 0;
  io::PlyFormat format = io::PlyFormat::binary_little_endian;
  int sh_degree = 0;
  bool has_normals = false;
  Vec3 bounds_min = Vec3::Zero(), bounds_max = Vec3::Zero();  // of the centres (scene units)
  double opacity_logit_min = 0, opacity_logit_max = 0;        // stored
  double opacity_min = 0, opacity_max = 0;                    // sigmoid(logit)
  double log_scale_min = 0, log_scale_max = 0;                // stored, over all three axes
  double scale_min = 0, scale_max = 0;                        // exp(log_scale)
  double quaternion_norm_min = 0, quaternion_norm_max = 0;    // stored rot_0..3 (not normalised)
  std::vector<std::string> ignored_properties;
};

PlySummary summarize_ply(const io::PlyReadResult& read);
std::string format_ply_summary(const std::string& path, const PlySummary& summary);
// The summary of a run archive (frames, time range, particles, per-step statistics).
std::string describe_run_archive(const std::string& path);

int run_info(const InfoOptions& options);

}  // namespace gsph::app
