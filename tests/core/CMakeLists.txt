fj_add_gtest(fj_core_tests
  SOURCES
    detector_options_test.cpp
    detector_test.cpp
    hand_frame_test.cpp
    segmentation_test.cpp
    tips_gaps_test.cpp
    synthetic_hand.cpp
  LIBS fj_core)

fj_add_gtest(fj_io_tests
  SOURCES
    coco_test.cpp
  LIBS fj_io)
