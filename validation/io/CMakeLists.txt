gsph_add_test(io_test
  SOURCES case_reader_test.cpp atomic_file_test.cpp run_archive_test.cpp vtk_series_test.cpp
    ply_reader_test.cpp ply_malformed_test.cpp ply_convert_test.cpp donut_scene_test.cpp
  LIBS gsph_io VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
