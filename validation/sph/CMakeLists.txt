gsph_add_test(sph_test
  SOURCES kernels_test.cpp neighborhood_test.cpp dfsph_test.cpp pair_kernels_test.cpp
    radius_filter_test.cpp boundary_hydrostatic_test.cpp state_errors_test.cpp
    shear_mode_lattice_rate_test.cpp
  LIBS gsph_sph gsph_cases)
# The brute-force squared distances of radius_filter_test round every operation, as the filter does.
set_source_files_properties(radius_filter_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
