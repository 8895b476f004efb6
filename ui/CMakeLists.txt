# Qt 6 user interface libraries. fj_charts is built always (fingerjoint-cli eval draws its plots
# with it, headless); the GUI's widgets only with FJ_BUILD_GUI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts)
add_subdirectory(charts)
# The labelling tool's library builds whenever Qt 6 Widgets is found, even with FJ_BUILD_GUI=OFF.
find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent)
add_subdirectory(labelling)
if(NOT FJ_BUILD_GUI)
  return()
endif()

# fingerjoint::ui - the widgets of the application.
find_package(Qt6 6.4 REQUIRED COMPONENTS TextToSpeech Network)
add_subdirectory(view3d)  # fj_view3d, when VTK 9 is found
set(CMAKE_AUTOMOC ON)
add_library(fj_ui
  background_dialog.cpp
  calibration_runner.cpp
  cv_qt.cpp
  detection_panel.cpp
  detector_option_strings.cpp
  evaluation_view.cpp
  first_start_wizard.cpp
  gui_startup.cpp
  language.cpp
  live_view.cpp
  main_window.cpp
  palette.cpp
  patient_window.cpp
  pipeline.cpp
  robot/target_export.cpp
  robot/target_publisher.cpp
  scan_controller.cpp
  session.cpp
  settings_dialog.cpp
  robot_frame_dialog.cpp
  stereo_calibration_dialog.cpp
  stereo_controller.cpp
  stereo_mode.cpp
)
target_include_directories(fj_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fj_ui
  PUBLIC fj_core fj_stability fj_sources fj_stereo fj_eval fj_charts fj_labelling Qt6::Widgets Qt6::Network
  PRIVATE Qt6::TextToSpeech)
if(TARGET fj_view3d)
  target_link_libraries(fj_ui PRIVATE fj_view3d)
  target_compile_definitions(fj_ui PRIVATE FJ_HAVE_VIEW3D=1)
endif()
target_compile_definitions(fj_ui PRIVATE FJ_VERSION="${PROJECT_VERSION}")
fj_set_warnings(fj_ui)
