# Scenes built in code (rig, rendered boards, hands as 3D joints) shared by the stereo tests.
add_library(fj_stereo_test_scenes STATIC test_scenes.cpp)
target_include_directories(fj_stereo_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fj_stereo_test_scenes PUBLIC fj_stereo GTest::gtest PRIVATE opencv_imgproc)
if(TARGET opencv_aruco)
  target_link_libraries(fj_stereo_test_scenes PRIVATE opencv_aruco)
  target_compile_definitions(fj_stereo_test_scenes PRIVATE FJ_HAVE_ARUCO=1)
endif()
fj_set_warnings(fj_stereo_test_scenes)

fj_add_gtest(fj_stereo_tests
  SOURCES
    board_test.cpp
    calibration_io_test.cpp
    calibration_test.cpp
    rectification_test.cpp
    stereo_detector_test.cpp
    triangulation_test.cpp
  LIBS fj_stereo_test_scenes fj_stereo fj_synth opencv_imgcodecs opencv_imgproc)

# The pipeline on generated pairs of both table colours (FJ_STEREO_ACCURACY_PAIRS per colour,
# default 14 dark and 40 light; 100 gives the 200-pair measurement of the README).
fj_add_gtest(fj_stereo_accuracy_tests
  SOURCES stereo_accuracy_test.cpp
  LIBS fj_stereo fj_synth fj_io)

# Runs the real fingerjoint-cli executable.
fj_add_gtest(fj_stereo_cli_tests
  SOURCES cli_stereo_test.cpp
  LIBS fj_stereo_test_scenes fj_stereo nlohmann_json::nlohmann_json)
target_compile_definitions(fj_stereo_cli_tests PRIVATE
  FJ_CLI="$<TARGET_FILE:fingerjoint-cli>"
  FJ_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(fj_stereo_cli_tests fingerjoint-cli)
