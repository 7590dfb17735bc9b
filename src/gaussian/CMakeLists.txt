add_library(gsph_gaussian
  spherical_harmonics.cpp
)
target_link_libraries(gsph_gaussian PUBLIC gsph_core)
