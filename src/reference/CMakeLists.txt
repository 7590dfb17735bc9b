add_library(gsph_reference
  complementarity.cpp
  density_system.cpp
  direct_solve.cpp
  direct_density_solve.cpp
  direct_divergence_solve.cpp
  factorization_workspace.cpp
  independent_complementarity.cpp
  independent_system.cpp
  jacobi_spectrum.cpp
)
target_link_libraries(gsph_reference PUBLIC gsph_sph SuiteSparse::all)
