gsph_add_test(direct_density_solve_test LIBS gsph_validation gsph_reference gsph_sim SANITIZE)
gsph_add_test(implicit_pressure_test LABEL validation
  LIBS gsph_validation gsph_reference gsph_sim)
gsph_add_test(hydrostatic_direct_test LABEL long TIMEOUT 7200
  LIBS gsph_validation gsph_reference gsph_sim)
gsph_add_test(settled_column_direct_test LABEL validation
  LIBS gsph_validation gsph_reference gsph_sim)
