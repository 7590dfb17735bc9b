gsph_add_test(gaussian_test
  SOURCES spherical_harmonics_test.cpp
  LIBS gsph_gaussian)
