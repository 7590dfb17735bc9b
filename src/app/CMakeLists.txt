add_executable(gsph
  main.cpp
  commands.cpp
  validate_command.cpp
)
target_link_libraries(gsph PRIVATE gsph_cases gsph_io CLI11::CLI11)
