add_library(gsph_reference
  density_system.cpp
  direct_solve.cpp
  direct_density_solve.cpp
)
target_link_libraries(gsph_reference PUBLIC gsph_sph SuiteSparse::all)
