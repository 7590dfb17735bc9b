add_executable(gsph
  main.cpp
  commands.cpp
  validate_command.cpp
  info_command.cpp
  render_command.cpp
  fill_command.cpp
  run_command.cpp
)
target_link_libraries(gsph PRIVATE gsph_output gsph_render gsph_validation gsph_sim gsph_io CLI11::CLI11)
