add_library(gsph_sph
  kernels.cpp
  neighborhood.cpp
)
target_link_libraries(gsph_sph PUBLIC gsph_core)
