// Every file the program writes goes to a temporary name in the same directory and is renamed into
// place, so that a crash leaves either the old file or the complete new one, never half a file.
#pragma once
#include <string>
#include <string_view>

namespace gsph::io {

// Writes `contents` to `path` atomically (temp file + fsync + rename). Throws InputError naming the
// path if the directory is not writable or the disk is full.
void write_file_atomically(const std::string& path, std::string_view contents);

// The temporary name used for `path` (same directory, so rename is atomic).
std::string temporary_path_for(const std::string& path);

// Renames a finished temporary file into place; throws InputError on failure.
void commit_temporary(const std::string& temporary, const std::string& path);

}  // namespace gsph::io
