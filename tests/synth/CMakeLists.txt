fj_add_gtest(fj_synth_tests
  SOURCES
    generator_test.cpp
    sequence_test.cpp
    stereo_test.cpp
  LIBS fj_synth opencv_calib3d opencv_imgproc)
if(TARGET opencv_aruco)
  target_link_libraries(fj_synth_tests PRIVATE opencv_aruco)
  target_compile_definitions(fj_synth_tests PRIVATE FJ_HAVE_ARUCO=1)
endif()

# Runs the real fingerjoint-cli executable.
fj_add_gtest(fj_synth_cli_tests
  SOURCES synth_cli_test.cpp
  LIBS fj_geometry nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(fj_synth_cli_tests PRIVATE
  FJ_CLI_EXECUTABLE="$<TARGET_FILE:fingerjoint-cli>")
add_dependencies(fj_synth_cli_tests fingerjoint-cli)
