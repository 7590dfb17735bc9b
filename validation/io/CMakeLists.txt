gsph_add_test(io_test
  SOURCES case_reader_test.cpp atomic_file_test.cpp
  LIBS gsph_io)
