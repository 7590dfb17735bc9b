gsph_add_test(sim_test
  SOURCES restart_test.cpp
  LIBS gsph_output)
gsph_add_test(sim_dfsph_test
  SOURCES determinism_test.cpp case_settings_test.cpp run_directory_test.cpp
          divergence_guard_test.cpp
  LIBS gsph_sim gsph_output gsph_cases)
gsph_add_test(sim_validation_test LABEL validation
  SOURCES fluid_cases_test.cpp resting_column_test.cpp
  LIBS gsph_sim gsph_cases)
gsph_add_test(known_failure_cases_test LABEL known_failure TIMEOUT 1800
  SOURCES known_failure_cases_test.cpp
  LIBS gsph_sim gsph_cases)
