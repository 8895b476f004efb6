# fingerjoint::core - the detector. OpenCV (core, imgproc, imgcodecs, videoio, calib3d) and Eigen only.
add_library(fj_core
  atomic_file.cpp
  background.cpp
  detector.cpp
  detector_options.cpp
  errors.cpp
  finger_band.cpp
  hand_frame.cpp
  image_io.cpp
  joints.cpp
  overlay.cpp
  segmentation.cpp
  tips_gaps.cpp
  types.cpp
  verification.cpp
)
add_library(fingerjoint::core ALIAS fj_core)
target_include_directories(fj_core PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(fj_core
  PUBLIC opencv_core opencv_imgproc Eigen3::Eigen
  PRIVATE opencv_imgcodecs)
target_include_directories(fj_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
fj_set_warnings(fj_core)
