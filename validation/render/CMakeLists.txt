gsph_add_test(rasterizer_test LIBS gsph_render SANITIZE)
gsph_add_test(projection_test LIBS gsph_render SANITIZE)
gsph_add_test(camera_test LIBS gsph_render SANITIZE)
gsph_add_test(color_correction_test LIBS gsph_render SANITIZE)
gsph_add_test(png_image_test LIBS gsph_render SANITIZE)
gsph_add_test(render_settings_test LIBS gsph_render SANITIZE)
gsph_add_test(donut_render_test LIBS gsph_render SANITIZE)
gsph_add_test(splat_test LIBS gsph_render SANITIZE)
# The run's PNG frame sink lives in the gsph program (app links render and sim): built from source.
if(TARGET gsph_sim)
  gsph_add_test(png_frame_sink_test
    SOURCES png_frame_sink_test.cpp ${GSPH_SOURCE_DIR}/src/app/png_frame_sink.cpp
    LIBS gsph_render gsph_sim)
endif()
