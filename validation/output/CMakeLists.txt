gsph_add_test(output_test
  SOURCES case_file_test.cpp
  LIBS gsph_output gsph_cases)
