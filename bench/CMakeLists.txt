# Google Benchmark programs: speed is measured here, never asserted in a test.
function(gsph_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/neighborhood_bench.cpp)
  gsph_add_bench(neighborhood_bench SOURCES neighborhood_bench.cpp LIBS gsph_sph)
endif()
file(GLOB GSPH_EXTRA_BENCH_LISTS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(list_file ${GSPH_EXTRA_BENCH_LISTS})
  include(${list_file})
endforeach()
