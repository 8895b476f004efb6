# fingerjoint::labelling - the labelling tool as one self-contained widget (LabellingWidget) that
# the fingerjoint application embeds as a mode; Qt 6 Widgets and Concurrent on top of core and io.
set(CMAKE_AUTOMOC ON)
add_library(fj_labelling
  compare_controller.cpp
  compare_panel.cpp
  detector_runner.cpp
  help_overlay.cpp
  image_convert.cpp
  image_list_model.cpp
  label_canvas.cpp
  label_document.cpp
  label_edits.cpp
  labelling_actions.cpp
  labelling_prompts.cpp
  labelling_widget.cpp
  labelling_window.cpp
  metadata_panel.cpp
  point_list.cpp
  skeleton_template.cpp
)
add_library(fingerjoint::labelling ALIAS fj_labelling)
# Headers are included as "labelling/<name>.h".
target_include_directories(fj_labelling PUBLIC ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(fj_labelling
  PUBLIC fj_core fj_io Qt6::Widgets
  PRIVATE Qt6::Concurrent)
target_compile_definitions(fj_labelling PRIVATE FJ_VERSION="${PROJECT_VERSION}")
fj_set_warnings(fj_labelling)
