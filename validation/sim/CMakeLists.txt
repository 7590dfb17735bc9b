gsph_add_test(restart_test LIBS gsph_sim)
gsph_add_test(determinism_test LIBS gsph_sim gsph_validation)
gsph_add_test(case_settings_test LIBS gsph_sim gsph_validation)
gsph_add_test(run_directory_test LIBS gsph_sim gsph_validation)
gsph_add_test(divergence_guard_test LIBS gsph_sim gsph_validation)
gsph_add_test(fluid_cases_test LABEL validation LIBS gsph_sim gsph_validation)
gsph_add_test(resting_column_test LABEL validation LIBS gsph_sim gsph_validation)
gsph_add_test(known_failure_cases_test LABEL known_failure TIMEOUT 1800
  LIBS gsph_sim gsph_validation)
