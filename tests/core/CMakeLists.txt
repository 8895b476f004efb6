fj_add_gtest(fj_core_tests
  SOURCES
    detector_options_test.cpp
  LIBS fj_core)
