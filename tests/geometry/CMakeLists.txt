fj_add_gtest(fj_geometry_tests
  SOURCES
    pinhole_camera_test.cpp
    ros_camera_info_test.cpp
    stereo_calibration_test.cpp
  LIBS fj_geometry opencv_calib3d)
