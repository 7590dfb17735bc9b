# Replay of the fuzz corpora with the normal compiler (no fuzzing time in CI): each fuzz target
# linked with replay_main.cpp runs every file of its corpus. scripts/fuzz.sh builds the real
# libFuzzer targets with clang in a separate build directory.
function(gsph_add_fuzz_replay name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_replay ${name}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${F_LIBS})
  target_include_directories(${name}_replay PRIVATE ${GSPH_SOURCE_DIR}/src)
  add_test(NAME FuzzReplay.${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(FuzzReplay.${name} PROPERTIES LABELS unit TIMEOUT 300)
  add_dependencies(sanitize_tests ${name}_replay)
endfunction()

gsph_add_fuzz_replay(ply_reader LIBS gsph_io)
gsph_add_fuzz_replay(case_file LIBS gsph_output)
gsph_add_fuzz_replay(transforms LIBS gsph_render)
