# Drawn hand-like silhouettes with truth: fixtures of the evaluation tests and the benchmark's
# fallback frames. Built whenever tests or benchmarks are.
add_library(fj_test_hands STATIC drawn_hand.cpp)
target_include_directories(fj_test_hands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fj_test_hands PUBLIC fj_io PRIVATE opencv_imgproc)
fj_set_warnings(fj_test_hands)

if(FJ_BUILD_TESTS)
  fj_add_gtest(fj_eval_tests
    SOURCES
      evaluation_test.cpp
      inputs_test.cpp
      metrics_test.cpp
      report_test.cpp
    LIBS fj_eval)

  fj_add_gtest(fj_charts_tests
    SOURCES charts_test.cpp
    LIBS fj_charts)

  # Runs the real fingerjoint-cli executable.
  fj_add_gtest(fj_eval_cli_tests
    SOURCES
      cli_eval_test.cpp
      real_data_test.cpp
    LIBS fj_test_hands fj_io)
  target_compile_definitions(fj_eval_cli_tests PRIVATE FINGERJOINT_CLI="$<TARGET_FILE:fingerjoint-cli>")
  add_dependencies(fj_eval_cli_tests fingerjoint-cli)
endif()
