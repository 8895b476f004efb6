# fingerjoint-bench (Google Benchmark): the detector's speed per frame size and per stage against
# one frame copy. Built in the normal build; run by `cmake --build build --target bench`, not by
# ctest (apart from one short smoke run so that it cannot rot).
find_package(benchmark REQUIRED)

add_executable(fingerjoint-bench
  bench_frames.cpp
  detector_bench.cpp
)
target_link_libraries(fingerjoint-bench PRIVATE fj_eval fj_test_hands benchmark::benchmark)
target_compile_definitions(fingerjoint-bench PRIVATE FJ_DATA_DIR="${FJ_DATA_DIR}")
fj_set_warnings(fingerjoint-bench)

add_custom_target(bench
  COMMAND fingerjoint-bench --benchmark_repetitions=7 --benchmark_min_time=0.2
          --benchmark_report_aggregates_only=true --benchmark_counters_tabular=true
  DEPENDS fingerjoint-bench
  USES_TERMINAL
  COMMENT "Running fingerjoint-bench (single-threaded; medians of 7 repetitions)")

if(FJ_BUILD_TESTS)
  add_test(NAME fingerjoint_bench_smoke
           COMMAND fingerjoint-bench --benchmark_min_time=0.01 --benchmark_filter=/640x480)
  set_tests_properties(fingerjoint_bench_smoke PROPERTIES TIMEOUT 300)
endif()
