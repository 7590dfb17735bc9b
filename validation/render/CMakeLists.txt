gsph_add_test(render_test
  SOURCES rasterizer_test.cpp projection_test.cpp camera_test.cpp color_correction_test.cpp
          png_image_test.cpp render_settings_test.cpp donut_render_test.cpp
          splat_test.cpp
  LIBS gsph_render)
# The run's PNG frame sink lives in the gsph program (app links render and sim): built from source.
if(TARGET gsph_sim)
  gsph_add_test(render_sink_test
    SOURCES png_frame_sink_test.cpp ${GSPH_SOURCE_DIR}/src/app/png_frame_sink.cpp
    LIBS gsph_render gsph_sim)
endif()
