cmake_minimum_required(VERSION 3.25)

# C is enabled because Debian's VTK config needs it (see ../shared/GUIDE.md).
project(FingerJoint
  VERSION 0.1.0
  DESCRIPTION "Finger joint detection for autonomous rheumatoid-arthritis ultrasound scans"
  HOMEPAGE_URL "https://example.invalid/fingerjoint"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FJ_BUILD_GUI "Build the Qt 6 application and its tests" ON)
option(FJ_BUILD_TESTS "Build the test suite" ON)
option(FJ_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FJ_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(FJ_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real labelled hand photos (tests using it skip when it is absent)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(FingerJointWarnings)
include(GNUInstallDirs)

# Only the OpenCV modules that do not link Qt 5 (never the GUI module or the contrib modules that
# pull it in).
find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

if(FJ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(app)
# Qt 6 at the top, so that its targets and macros are seen in every folder (ui, translations, tests).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets)
add_subdirectory(ui)  # always: fj_charts draws the CLI's evaluation plots; widgets need FJ_BUILD_GUI
if(TARGET fj_ui)
  add_subdirectory(translations)  # embedded into fj_ui's resources
endif()
if(FJ_BUILD_TESTS OR FJ_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
add_subdirectory(packaging)
