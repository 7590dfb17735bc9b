#include "app/run_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "core/errors.h"
#include "io/ply_reader.h"

namespace gsph::app {

namespace fs = std::filesystem;

void require_input_file(const std::string& path, const std::string& source, const std::string& key) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw InputError(source, key, "an existing file", path + " (no such file)");
  if (fs::is_directory(status)) throw InputError(source, key, "a regular file", path + " (a directory)");
  if (!fs::is_regular_file(status))
    throw InputError(source, key, "a regular file", path + " (not a regular file)");
  if (fs::file_size(path, error) == 0 && !error)
    throw InputError(source, key, "a non-empty file", path + " (0 bytes)");
}

void require_scene_file(const std::string& path, const std::string& source, const std::string& key) {
  require_input_file(path, source, key);
  if (io::declared_gaussians(path) == 0)
    throw InputError(source, key, "a scene with at least one Gaussian", path + " (element vertex 0)");
}

const std::vector<std::string>& run_directory_entries() {
  static const std::vector<std::string> names = {
      "case.json", "stats.csv", "residual_history.csv", "summary.json", "run.h5",
      "run_frames", "vtk",      "frames",               "frames.mp4", "fidelity.csv"};
  return names;
}

namespace {

bool is_run_entry(const std::string& name) {
  for (const std::string& own : run_directory_entries())
    if (name == own || name.rfind(own + ".tmp", 0) == 0) return true;  // or its temporary
  return false;
}

// The first input that is (by identity) a file somewhere below `dir`, or "".
std::string input_inside(const fs::path& dir, const std::vector<std::string>& inputs) {
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(dir, error); !error && it != fs::end(it);
       it.increment(error)) {
    for (const std::string& input : inputs) {
      std::error_code same_error;
      if (fs::equivalent(it->path(), input, same_error)) return input;
    }
  }
  return "";
}

void require_creatable(const fs::path& dir) {
  fs::path ancestor = fs::absolute(dir).parent_path();
  std::error_code error;
  while (!ancestor.empty() && !fs::exists(ancestor, error)) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, error))
    throw InputError(dir.string(), "-o", "a directory that can be created",
                     ancestor.string() + " is not a directory");
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0)
    throw InputError(dir.string(), "-o", "a directory that can be created",
                     ancestor.string() + " is not writable");
}

}  // namespace

void check_run_directory(const std::string& run_dir, RunDirectoryUse use,
                         const std::vector<std::string>& inputs) {
  const fs::path dir(run_dir);
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);
  const char* flag = use == RunDirectoryUse::resume ? "--resume" : "-o";
  if (!fs::exists(status)) {
    if (use == RunDirectoryUse::resume)
      throw InputError(run_dir, flag, "the directory of an interrupted run", "no such directory");
    require_creatable(dir);
    return;
  }
  if (!fs::is_directory(status))
    throw InputError(run_dir, flag, "a directory for the run",
                     "an existing file that is not a directory");
  const std::string inside = input_inside(dir, inputs);
  if (!inside.empty())
    throw InputError(run_dir, flag, "a run directory that holds none of the run's inputs",
                     inside + " is inside it (choose another -o)");
  if (use == RunDirectoryUse::resume) return;
  std::vector<std::string> entries, foreign;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    entries.push_back(entry.path().filename().string());
    if (!is_run_entry(entries.back())) foreign.push_back(entries.back());
  }
  if (entries.empty()) return;
  const std::string first = entries.front() + (entries.size() > 1 ? ", ..." : "");
  if (use == RunDirectoryUse::fresh)
    throw InputError(run_dir, flag,
                     "a new or empty directory (it belongs to one run: --overwrite replaces an "
                     "earlier run, gsph run --resume DIR continues an interrupted one)",
                     "a directory holding " + std::to_string(entries.size()) + " entries (" + first + ")");
  if (!foreign.empty())
    throw InputError(run_dir, "--overwrite",
                     "the directory of an earlier run (only what gsph run writes: case.json, "
                     "stats.csv, run.h5, vtk/, frames/, ...)",
                     "also " + foreign.front() + (foreign.size() > 1 ? " and more" : "") +
                         ", which --overwrite would delete");
}

void empty_run_directory(const std::string& run_dir) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(run_dir, error)) {
    if (!is_run_entry(entry.path().filename().string())) continue;  // check_run_directory refused it
    fs::remove_all(entry.path(), error);
    if (error)
      throw InputError(entry.path().string(), "--overwrite", "an earlier run's file that can be removed",
                       error.message());
  }
}

}  // namespace gsph::app
