// A thin RAII layer over the HDF5 C API: owned handles that close themselves, and the few typed
// reads and writes the run archive needs. HDF5 errors become InputError naming the file and object.
#pragma once
#include <hdf5.h>

#include <span>
#include <functional>
#include <string>
#include <vector>

namespace gsph::io::h5 {

// An owned hid_t with its close function (H5Fclose, H5Gclose, ...).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();

  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

// Silences HDF5's own error printing for the lifetime of the process (we report our own errors).
void silence_library_errors();
// Keeps the HDF5 library from registering its atexit clean-up. Call first thing in main: after a
// write failed (disk full) HDF5 holds a half-closed file that its exit clean-up dereferences
// (a crash after the error message, measured under `ulimit -f`); every file of ours is closed
// explicitly, so the clean-up has nothing left to save.
void skip_library_exit_cleanup();
// Writes an HDF5 file as path.tmp<pid>, flushes, closes and renames it over path; on any error
// the temporary is removed and the error rethrown, so path is either the old or the new file.
void write_file_atomically(const std::string& path, const std::function<void(hid_t file)>& fill);

Handle create_file(const std::string& path);  // truncates
Handle open_file_read(const std::string& path);  // InputError if not an HDF5 file
Handle create_group(hid_t parent, const std::string& name);
Handle open_group(hid_t parent, const std::string& name, const std::string& file_for_errors);
bool exists(hid_t parent, const std::string& name);
// Names of the links directly under `group`, in creation/name order.
std::vector<std::string> child_names(hid_t group);

// 1-D datasets, chunked and deflate-compressed when large enough to pay.
void write_doubles(hid_t parent, const std::string& name, std::span<const double> values);
void write_uint32(hid_t parent, const std::string& name, std::span<const std::uint32_t> values);
void write_uint8(hid_t parent, const std::string& name, std::span<const std::uint8_t> values);
void write_floats(hid_t parent, const std::string& name, std::span<const float> values);
void write_string(hid_t parent, const std::string& name, const std::string& text);

std::vector<double> read_doubles(hid_t parent, const std::string& name, const std::string& file);
std::vector<std::uint32_t> read_uint32(hid_t parent, const std::string& name, const std::string& file);
std::vector<std::uint8_t> read_uint8(hid_t parent, const std::string& name, const std::string& file);
std::vector<float> read_floats(hid_t parent, const std::string& name, const std::string& file);
std::string read_string(hid_t parent, const std::string& name, const std::string& file);

void write_double_attribute(hid_t object, const std::string& name, double value);
double read_double_attribute(hid_t object, const std::string& name, const std::string& file);

// The HDF5 library version as "major.minor.release".
std::string library_version();

}  // namespace gsph::io::h5
