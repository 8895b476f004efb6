# fingerjoint::synth - the synthetic hand generator (Qt-free): parametric 3D hand, ray-cast
# rendering through the pinhole camera model, ground truth, stereo pairs and calibration boards.
add_library(fj_synth
  generator.cpp
  hand_model.cpp
  height_field.cpp
  renderer.cpp
  scene.cpp
  stereo.cpp
  synth_json.cpp
  table.cpp
)
add_library(fingerjoint::synth ALIAS fj_synth)
target_link_libraries(fj_synth
  PUBLIC fj_geometry fj_core fj_io opencv_core opencv_imgproc Eigen3::Eigen nlohmann_json::nlohmann_json)
fj_set_warnings(fj_synth)

# ChArUco boards need OpenCV's aruco module (libopencv-contrib-dev; it does not link Qt).
find_package(OpenCV QUIET COMPONENTS aruco)
if(TARGET opencv_aruco)
  target_link_libraries(fj_synth PRIVATE opencv_aruco)
  target_compile_definitions(fj_synth PRIVATE FJ_HAVE_ARUCO=1)
endif()
