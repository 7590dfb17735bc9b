#include "app/info_command.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "io/case_reader.h"
#include "io/run_archive.h"
#include "output/case_file.h"

namespace gsph::app {

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const char* format_name(io::PlyFormat f) {
  switch (f) {
    case io::PlyFormat::binary_little_endian: return "binary little endian";
    case io::PlyFormat::binary_big_endian: return "binary big endian";
    case io::PlyFormat::ascii: return "ascii";
  }
  return "?";
}

struct Span {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
};

}  // namespace

InfoFileKind detect_info_file_kind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable .ply or run archive (.h5)", "cannot open it");
  char head[8] = {};
  in.read(head, sizeof head);
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  if (start.rfind("ply\n", 0) == 0 || start.rfind("ply\r\n", 0) == 0) return InfoFileKind::ply;
  if (start == std::string("\x89HDF\r\n\x1a\n", 8)) return InfoFileKind::run_archive;
  const std::string ext = lower_extension(path);
  if (ext == ".ply") return InfoFileKind::ply;  // the reader says what is wrong with it
  if (ext == ".h5" || ext == ".hdf5") return InfoFileKind::run_archive;
  throw InputError(path, "", "a 3DGS .ply or a run archive run.h5",
                   "a file that starts with neither \"ply\" nor the HDF5 signature");
}

PlySummary summarize_ply(const io::PlyReadResult& read) {
  const io::GaussianCloud& c = read.cloud;
  PlySummary s;
  s.vertices_in_file = read.vertices_in_file;
  s.gaussians = c.size();
  s.dropped_non_finite = read.dropped_non_finite;
  s.dropped_zero_rotation = read.dropped_zero_rotation;
  s.format = read.format;
  s.sh_degree = c.sh_degree;
  s.has_normals = c.has_normals;
  s.ignored_properties = read.ignored_properties;
  if (c.size() == 0) return s;
  Span x[3], logit, log_scale, qnorm;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      x[k].add(c.position[3 * i + k]);
      log_scale.add(c.log_scale[3 * i + k]);
    }
    logit.add(c.opacity_logit[i]);
    double q2 = 0;
    for (int k = 0; k < 4; ++k) q2 += double(c.rotation_wxyz[4 * i + k]) * c.rotation_wxyz[4 * i + k];
    qnorm.add(std::sqrt(q2));
  }
  s.bounds_min = Vec3(x[0].min, x[1].min, x[2].min);
  s.bounds_max = Vec3(x[0].max, x[1].max, x[2].max);
  s.opacity_logit_min = logit.min;
  s.opacity_logit_max = logit.max;
  s.opacity_min = io::activate_opacity(logit.min);  // sigmoid and exp are monotone
  s.opacity_max = io::activate_opacity(logit.max);
  s.log_scale_min = log_scale.min;
  s.log_scale_max = log_scale.max;
  s.scale_min = std::exp(log_scale.min);
  s.scale_max = std::exp(log_scale.max);
  s.quaternion_norm_min = qnorm.min;
  s.quaternion_norm_max = qnorm.max;
  return s;
}

std::string format_ply_summary(const std::string& path, const PlySummary& s) {
  std::ostringstream out;
  out.precision(6);
  out << path << ": 3DGS point cloud (" << format_name(s.format) << ")\n";
  out << "  gaussians       " << s.gaussians;
  if (s.gaussians != s.vertices_in_file)
    out << " of " << s.vertices_in_file << " in the file (dropped: " << s.dropped_non_finite
        << " non-finite, " << s.dropped_zero_rotation << " zero quaternion)";
  out << "\n  SH degree       " << s.sh_degree << " (" << (s.sh_degree + 1) * (s.sh_degree + 1)
      << " coefficients per channel)\n";
  out << "  normals         " << (s.has_normals ? "yes" : "no") << "\n";
  if (!s.ignored_properties.empty()) {
    out << "  ignored         ";
    for (const std::string& p : s.ignored_properties) out << p << " ";
    out << "\n";
  }
  if (s.gaussians == 0) return out.str();
  out << "  bounds min      " << s.bounds_min.x() << " " << s.bounds_min.y() << " " << s.bounds_min.z() << "\n";
  out << "  bounds max      " << s.bounds_max.x() << " " << s.bounds_max.y() << " " << s.bounds_max.z() << "\n";
  const Vec3 extent = s.bounds_max - s.bounds_min;
  out << "  extent          " << extent.x() << " " << extent.y() << " " << extent.z() << "\n";
  out << "  opacity         " << s.opacity_min << " .. " << s.opacity_max << "  (logit "
      << s.opacity_logit_min << " .. " << s.opacity_logit_max << ")\n";
  out << "  scale           " << s.scale_min << " .. " << s.scale_max << "  (log " << s.log_scale_min
      << " .. " << s.log_scale_max << ")\n";
  out << "  |quaternion|    " << s.quaternion_norm_min << " .. " << s.quaternion_norm_max
      << "  (stored, normalised on use)\n";
  return out.str();
}

std::string describe_run_archive(const std::string& path) {
  const io::ArchiveSummary a = io::read_archive_summary(path);
  std::ostringstream out;
  out << path << ": run archive\n";
  out << "  version         " << a.project_version << "\n";
  out << "  libraries       " << a.library_versions << "\n";
  try {
    const nlohmann::json c = nlohmann::json::parse(a.case_json);
    out << "  case            " << c.value("description", std::string("(no description)")) << "\n";
  } catch (const nlohmann::json::exception&) {
    out << "  case            (unreadable JSON)\n";
  }
  out << "  particles       " << a.particle_count << "\n";
  out << "  frames          " << a.frame_times_s.size();
  if (!a.frame_times_s.empty())
    out << " (t = " << a.frame_times_s.front() << " .. " << a.frame_times_s.back() << " s)";
  out << "\n  steps           " << a.stats.rows.size() << "\n";
  // Per-step statistics summary: means and worst values of the table's columns.
  for (std::size_t c = 0; c < a.stats.columns.size(); ++c) {
    const std::string& name = a.stats.columns[c];
    if (name == "step" || a.stats.rows.empty()) continue;
    double sum = 0, lo = a.stats.rows[0][c], hi = lo;
    for (const auto& row : a.stats.rows) {
      sum += row[c];
      lo = std::min(lo, row[c]);
      hi = std::max(hi, row[c]);
    }
    out << "    " << std::left << std::setw(34) << name << " mean " << std::setw(12)
        << sum / a.stats.rows.size() << " min " << std::setw(12) << lo << " max " << hi << "\n";
  }
  if (!a.convergence_steps.empty()) {
    out << "  residual histories at steps";
    for (long step : a.convergence_steps) out << " " << step;
    out << "\n";
  }
  out << "  checkpoint      ";
  if (a.has_checkpoint)
    out << "step " << a.checkpoint_step << ", t = " << a.checkpoint_time_s << " s\n";
  else
    out << "none\n";
  return out.str();
}

int run_info(const InfoOptions& options) {
  if (options.case_reference) {
    output::RunCase defaults;
    io::FieldDescriber describer;
    visit_fields(describer, defaults);
    std::cout << io::describe_as_markdown(describer.rows());
    return 0;
  }
  if (options.file.empty()) throw InputError("gsph info", "FILE", "a .ply or run.h5 (or --case-reference)", "nothing");
  switch (detect_info_file_kind(options.file)) {
    case InfoFileKind::ply:
      std::cout << format_ply_summary(options.file, summarize_ply(io::read_ply(options.file)));
      return 0;
    case InfoFileKind::run_archive:
      std::cout << describe_run_archive(options.file);
      return 0;
  }
  return 2;
}

}  // namespace gsph::app
