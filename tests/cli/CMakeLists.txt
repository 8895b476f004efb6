fj_add_gtest(fj_cli_tests
  SOURCES cli_test.cpp
  LIBS fj_core nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(fj_cli_tests PRIVATE FJ_CLI="$<TARGET_FILE:fingerjoint-cli>")
add_dependencies(fj_cli_tests fingerjoint-cli)
