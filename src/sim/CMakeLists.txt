add_library(gsph_sim
  case_settings.cpp
  divergence_guard.cpp
  initial_state.cpp
  simulation.cpp
  covariance_hook.cpp
  run_directory.cpp
  run_case.cpp
  scene_fluid.cpp
)
target_link_libraries(gsph_sim PUBLIC gsph_sph gsph_io gsph_reference gsph_gaussian)
