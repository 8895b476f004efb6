# Test suite: GoogleTest for core and the CLI, QtTest for the UI, Google Benchmark in benchmarks/.
include(GoogleTest)

# Real photos (../shared/data by default); tests that need them skip with a message when absent.
set(FJ_TEST_DATA_DIR "${FJ_DATA_DIR}")

# fj_add_gtest(name SOURCES ... LIBS ...): one GoogleTest executable registered with CTest.
function(fj_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FJ_DATA_DIR="${FJ_TEST_DATA_DIR}"
    FJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fj_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

if(FJ_BUILD_TESTS)
  add_subdirectory(core)
  add_subdirectory(geometry)
  add_subdirectory(synth)
  add_subdirectory(cli)
  add_subdirectory(labelling)
  add_subdirectory(packaging)
  add_subdirectory(stereo)
  if(TARGET fj_view3d)
    add_subdirectory(view3d)
  endif()
  if(FJ_BUILD_GUI)
    add_subdirectory(ui)
  endif()
endif()
add_subdirectory(eval)  # its drawn-hand fixtures serve the benchmarks too
if(FJ_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
