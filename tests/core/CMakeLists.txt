fj_add_gtest(fj_core_tests
  SOURCES
    atomic_file_test.cpp
    detector_options_test.cpp
    detector_test.cpp
    hand_frame_test.cpp
    joints_test.cpp
    segmentation_test.cpp
    tips_gaps_test.cpp
    verification_test.cpp
    synthetic_hand.cpp
  LIBS fj_core)

fj_add_gtest(fj_io_tests
  SOURCES
    coco_test.cpp
  LIBS fj_io)

# The detector on the real labelled photos (FJ_DATA_DIR); skips when they are absent.
fj_add_gtest(fj_real_data_tests
  SOURCES
    real_data_test.cpp
  LIBS fj_core fj_io)

fj_add_gtest(fj_stability_tests
  SOURCES
    stability_test.cpp
  LIBS fj_stability)

fj_add_gtest(fj_sources_tests
  SOURCES
    frame_source_test.cpp
  LIBS fj_sources opencv_imgcodecs opencv_videoio)
