gsph_add_bench(rasterize_bench SOURCES rasterize_bench.cpp LIBS gsph_render)
target_compile_definitions(rasterize_bench PRIVATE GSPH_SOURCE_DIR="${GSPH_SOURCE_DIR}")
