# The instruction set the build targets. GSPH_MARCH=auto (the default) builds for x86-64-v3 (AVX2,
# FMA, BMI2) when the compiler accepts it and the building machine runs it, else for the
# compiler's baseline; any other value is passed as -march (x86-64 for a binary that runs on any
# x86-64, native for this machine). The choice is part of the version string in run archives.
# With FMA the compiler fuses a * b + c, so runs differ from a baseline build in the last bits;
# both are deterministic for any thread count.
set(GSPH_MARCH "auto" CACHE STRING "Instruction set: auto, or a -march value (x86-64, native, ...)")
set(GSPH_MARCH_FLAG "")
if(GSPH_MARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                        GSPH_MACHINE_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(GSPH_MACHINE_RUNS_X86_64_V3)
    set(GSPH_MARCH_FLAG "-march=x86-64-v3")
  endif()
elseif(GSPH_MARCH)
  set(GSPH_MARCH_FLAG "-march=${GSPH_MARCH}")
endif()
if(GSPH_MARCH_FLAG)
  add_compile_options(${GSPH_MARCH_FLAG})
  string(REPLACE "-march=" "" GSPH_INSTRUCTION_SET "${GSPH_MARCH_FLAG}")
else()
  set(GSPH_INSTRUCTION_SET "compiler baseline")
endif()
message(STATUS "Instruction set: ${GSPH_INSTRUCTION_SET}")
