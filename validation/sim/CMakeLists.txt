gsph_add_test(sim_test
  SOURCES restart_test.cpp
  LIBS gsph_sim)
