fj_add_gtest(fj_core_tests
  SOURCES
    detector_options_test.cpp
  LIBS fj_core)

fj_add_gtest(fj_io_tests
  SOURCES
    coco_test.cpp
  LIBS fj_io)

fj_add_gtest(fj_stability_tests
  SOURCES
    stability_test.cpp
  LIBS fj_stability)

fj_add_gtest(fj_sources_tests
  SOURCES
    frame_source_test.cpp
  LIBS fj_sources opencv_imgcodecs opencv_videoio)
