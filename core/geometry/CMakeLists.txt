# fingerjoint::geometry - pinhole camera model, stereo calibration file, ROS camera_info files.
add_library(fj_geometry
  pinhole_camera.cpp
  ros_camera_info.cpp
  stereo_calibration.cpp
)
add_library(fingerjoint::geometry ALIAS fj_geometry)
target_link_libraries(fj_geometry
  PUBLIC fj_core opencv_core Eigen3::Eigen
  PRIVATE opencv_calib3d)
fj_set_warnings(fj_geometry)
