gsph_add_bench(dfsph_step_bench SOURCES dfsph_step_bench.cpp LIBS gsph_output)
target_compile_definitions(dfsph_step_bench PRIVATE GSPH_SOURCE_DIR="${GSPH_SOURCE_DIR}")
