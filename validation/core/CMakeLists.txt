gsph_add_test(core_test
  SOURCES particle_set_test.cpp discarding_resize_test.cpp uninitialized_allocator_test.cpp
  LIBS gsph_core)
