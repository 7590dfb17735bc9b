add_library(gsph_io
  atomic_file.cpp
  case_reader.cpp
  ply_header.cpp
  ply_reader.cpp
  ply_writer.cpp
  ply_convert.cpp
  particle_fields.cpp
  vtk_series.cpp
  hdf5_file.cpp
  run_archive.cpp
)
target_link_libraries(gsph_io PUBLIC gsph_core nlohmann_json::nlohmann_json
  PRIVATE ${HDF5_C_LIBRARIES} VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(gsph_io SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
