// Fuzz target of the case-file loader: JSON text -> output::RunCase through the same steps as
// output::load_run_case (parse, top-level object, read_settings and the cross-field checks).
// Anything but a RunCase or a gsph::InputError is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "io/case_reader.h"
#include "output/case_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json root =
        gsph::io::parse_json_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const gsph::output::RunCase settings = gsph::output::read_run_case(root, "fuzz.json");
    // The effective case written to a run directory must read back.
    gsph::output::read_run_case(gsph::io::write_settings(settings), "effective.json");
  } catch (const gsph::InputError&) {
  }
  return 0;
}
