# The app is an executable: its command functions are compiled into the test directly.
gsph_add_test(app_test
  SOURCES info_command_test.cpp ${GSPH_SOURCE_DIR}/src/app/info_command.cpp
  LIBS gsph_io)
