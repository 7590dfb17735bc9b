// Writes a GaussianCloud in the standard 3DGS layout (the property order of the 3DGS reference
// code, normals only if the cloud has them), so that 3DGS viewers open it. Floats are written
// exactly (binary as is, ascii in shortest round-trip form): read -> write -> read is bit-identical.
#pragma once
#include <string>

#include "io/ply_gaussians.h"

namespace gsph::io {

// The whole file as bytes.
std::string format_ply(const GaussianCloud& cloud, PlyFormat format);

// Writes the file atomically (temporary name + rename); InputError if it cannot be written.
void write_ply(const std::string& path, const GaussianCloud& cloud,
               PlyFormat format = PlyFormat::binary_little_endian);

}  // namespace gsph::io
