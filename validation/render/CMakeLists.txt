gsph_add_test(render_test
  SOURCES rasterizer_test.cpp projection_test.cpp camera_test.cpp color_correction_test.cpp
          png_image_test.cpp render_settings_test.cpp donut_render_test.cpp
  LIBS gsph_render)
