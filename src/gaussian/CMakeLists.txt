add_library(gsph_gaussian
  spherical_harmonics.cpp
  covariance.cpp
  velocity_gradient.cpp
  covariance_update.cpp
  sh_rotation.cpp
)
target_link_libraries(gsph_gaussian PUBLIC gsph_core gsph_sph)
