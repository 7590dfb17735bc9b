add_library(gsph_io
  atomic_file.cpp
  case_reader.cpp
)
target_link_libraries(gsph_io PUBLIC gsph_core nlohmann_json::nlohmann_json)
