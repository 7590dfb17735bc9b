gsph_add_test(io_test
  SOURCES case_reader_test.cpp atomic_file_test.cpp run_archive_test.cpp vtk_series_test.cpp
  LIBS gsph_io VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
