// Fuzz target of the 3DGS .ply reader (io::parse_ply): any bytes give a GaussianCloud or a
// gsph::InputError; a crash, a sanitizer report or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "io/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const gsph::io::PlyReadResult r =
        gsph::io::parse_ply(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
    // Every field must hold exactly size() Gaussians: a reader bug would show here.
    const gsph::io::GaussianCloud& c = r.cloud;
    if (c.position.size() != 3 * c.size() || c.rotation_wxyz.size() != 4 * c.size() ||
        c.sh_rest.size() != std::size_t(c.rest_per_gaussian()) * c.size())
      __builtin_trap();
  } catch (const gsph::InputError&) {
  }
  return 0;
}
