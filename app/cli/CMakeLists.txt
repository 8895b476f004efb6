# The command implementations are a library so that tests can call them; main.cpp only parses.
add_library(fj_cli_commands
  calibrate_command.cpp
  compare_labels_command.cpp
  detect_command.cpp
  detect_stereo_command.cpp
  eval_command.cpp
  import_ros_command.cpp
  synth_command.cpp
)
target_include_directories(fj_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fj_cli_commands PUBLIC fj_core fj_io fj_eval fj_charts PRIVATE fj_synth fj_stereo)
target_compile_definitions(fj_cli_commands PUBLIC FJ_VERSION="${PROJECT_VERSION}")
fj_set_warnings(fj_cli_commands)

add_executable(fingerjoint-cli main.cpp)
target_link_libraries(fingerjoint-cli PRIVATE fj_cli_commands CLI11::CLI11)
fj_set_warnings(fingerjoint-cli)
install(TARGETS fingerjoint-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
