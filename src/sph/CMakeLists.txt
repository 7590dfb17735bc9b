add_library(gsph_sph
  kernels.cpp
  neighborhood.cpp
  radius_filter.cpp
  pair_kernels.cpp
  boundary_akinci2012.cpp
  boundary_aabb.cpp
  density_and_factor.cpp
  pressure_update.cpp
  divergence_solve.cpp
  density_solve.cpp
  forces.cpp
  advect.cpp
  time_step.cpp
)
target_link_libraries(gsph_sph PUBLIC gsph_core)
