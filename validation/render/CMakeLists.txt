gsph_add_test(render_test
  SOURCES rasterizer_test.cpp projection_test.cpp camera_test.cpp color_correction_test.cpp
          png_image_test.cpp render_settings_test.cpp donut_render_test.cpp
          splat_test.cpp
  LIBS gsph_render)
# The run's PNG frame sink (src/output/).
if(TARGET gsph_output)
  gsph_add_test(render_sink_test
    SOURCES png_frame_sink_test.cpp
    LIBS gsph_output)
endif()
