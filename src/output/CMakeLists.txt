add_library(gsph_output
  case_file.cpp
  run_checkpoint.cpp
  vtk_frame_sink.cpp
  archive_frame_sink.cpp
  png_frame_sink.cpp
)
target_link_libraries(gsph_output PUBLIC gsph_sim gsph_render gsph_io)
