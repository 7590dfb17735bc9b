add_library(gsph_render
  camera.cpp
  projection.cpp
  color_correction.cpp
  rasterizer.cpp
  splat.cpp
  tile_bins.cpp
  tile_compositing.cpp
  png_image.cpp
  render_settings.cpp
  fluid_silhouette.cpp
  fidelity.cpp
)
target_link_libraries(gsph_render PUBLIC gsph_core gsph_gaussian gsph_io PNG::PNG nlohmann_json::nlohmann_json)
