# QtTest tests of the widgets, run under the offscreen platform (no display needed).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)

function(fj_add_qttest name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE fj_ui Qt6::Test ${ARGN})
  target_compile_definitions(${name} PRIVATE FJ_DATA_DIR="${FJ_TEST_DATA_DIR}")
  fj_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/${name}_config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/${name}_data"
    TIMEOUT 300)
endfunction()

fj_add_qttest(main_window_test)
fj_add_qttest(patient_window_test)
fj_add_qttest(session_test)
fj_add_qttest(settings_dialog_test)
fj_add_qttest(first_start_wizard_test)
fj_add_qttest(evaluation_view_test fj_synth)
fj_add_qttest(translation_test)
# The same test on a Danish system locale: the default language is Danish.
add_test(NAME translation_test_danish_locale COMMAND translation_test defaultFollowsTheSystemLocale)
set_tests_properties(translation_test_danish_locale PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=da_DK.UTF-8;LANGUAGE=;LC_ALL=;LC_MESSAGES=;FJ_EXPECT_SYSTEM_LANGUAGE=da;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/translation_test_danish_config"
  TIMEOUT 120)
fj_add_qttest(target_publisher_test)
fj_add_qttest(stereo_pipeline_test fj_synth)
fj_add_qttest(pipeline_replay_test)
fj_add_qttest(calibration_runner_test fj_synth)
fj_add_qttest(robot_frame_dialog_test fj_synth)
# The application binary's command line (screenshots and times), run as a user runs it.
add_test(NAME gui_command_line_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_command_line_test.sh $<TARGET_FILE:fingerjoint>
          ${CMAKE_CURRENT_BINARY_DIR}/gui_command_line_test)
set_tests_properties(gui_command_line_test PROPERTIES TIMEOUT 200)
