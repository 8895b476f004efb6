fj_add_gtest(fj_stereo_tests
  SOURCES
    triangulation_test.cpp
  LIBS fj_stereo)
