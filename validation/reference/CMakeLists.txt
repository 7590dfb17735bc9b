gsph_add_test(reference_test
  SOURCES direct_density_solve_test.cpp
  LIBS gsph_cases gsph_reference gsph_sim)
gsph_add_test(implicit_pressure_test LABEL validation
  SOURCES implicit_pressure_test.cpp
  LIBS gsph_cases gsph_reference gsph_sim)
gsph_add_test(hydrostatic_direct_test LABEL long TIMEOUT 7200
  SOURCES hydrostatic_direct_test.cpp
  LIBS gsph_cases gsph_reference gsph_sim)
gsph_add_test(settled_column_direct_test LABEL validation
  SOURCES settled_column_direct_test.cpp
  LIBS gsph_cases gsph_reference gsph_sim)
