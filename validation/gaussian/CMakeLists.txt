gsph_add_test(gaussian_test
  SOURCES spherical_harmonics_test.cpp
    covariance_test.cpp velocity_gradient_test.cpp covariance_update_test.cpp covariance_cases_test.cpp
    sh_rotation_test.cpp covariance_stretch_limit_test.cpp scene_placement_test.cpp
  LIBS gsph_gaussian gsph_cases gsph_io)
gsph_add_test(filling_test
  SOURCES filling_test.cpp
  LIBS gsph_gaussian gsph_cases)
gsph_add_test(filling_cases_test LABEL validation
  SOURCES filling_cases_test.cpp
  LIBS gsph_cases gsph_io)
gsph_add_test(covariance_dynamic_test LABEL validation
  SOURCES covariance_dynamic_test.cpp
  LIBS gsph_cases gsph_sim)
gsph_add_test(initial_relaxation_test
  SOURCES initial_relaxation_test.cpp
  LIBS gsph_gaussian)
