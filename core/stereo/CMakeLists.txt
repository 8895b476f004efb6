# fingerjoint::stereo - stereo calibration, rectification, triangulation of the detected joints and
# the robot's scan targets (Qt-free).
find_package(Threads REQUIRED)
add_library(fj_stereo
  board.cpp
  calibration_io.cpp
  centre_line.cpp
  rectification.cpp
  scan_target.cpp
  stereo_accuracy.cpp
  stereo_calibrator.cpp
  stereo_detector.cpp
  stereo_json.cpp
  stereo_result.cpp
  triangulation.cpp
)
add_library(fingerjoint::stereo ALIAS fj_stereo)
target_link_libraries(fj_stereo
  PUBLIC fj_geometry fj_core fj_stability fj_io opencv_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE opencv_calib3d opencv_imgproc opencv_imgcodecs Threads::Threads)
fj_set_warnings(fj_stereo)

# ChArUco boards need OpenCV's aruco module (libopencv-contrib-dev; it does not link Qt).
find_package(OpenCV QUIET COMPONENTS aruco)
if(TARGET opencv_aruco)
  target_link_libraries(fj_stereo PRIVATE opencv_aruco)
  target_compile_definitions(fj_stereo PRIVATE FJ_HAVE_ARUCO=1)
endif()
