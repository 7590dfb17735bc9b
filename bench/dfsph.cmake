gsph_add_bench(dfsph_step_bench SOURCES dfsph_step_bench.cpp LIBS gsph_sim)
