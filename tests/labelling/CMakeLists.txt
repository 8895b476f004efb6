# The labelling tool: its Qt-free comparison maths and CLI (GoogleTest), and its widget (QtTest,
# offscreen, with its own settings folder so that tests never touch the user's settings).
fj_add_gtest(fj_label_compare_tests
  SOURCES label_compare_test.cpp
  LIBS fj_io)

fj_add_gtest(fj_compare_labels_cli_tests
  SOURCES compare_labels_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(fj_compare_labels_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(fj_compare_labels_cli_tests PRIVATE FJ_CLI="$<TARGET_FILE:fingerjoint-cli>")
add_dependencies(fj_compare_labels_cli_tests fingerjoint-cli)

if(TARGET fj_labelling)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  # fj_add_qtest(name source): one QtTest executable, run offscreen with a private XDG_CONFIG_HOME.
  function(fj_add_qtest name source)
    add_executable(${name} ${source})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE fj_labelling Qt6::Test opencv_imgcodecs)
    target_compile_definitions(${name} PRIVATE
      FJ_DATA_DIR="${FJ_TEST_DATA_DIR}")
    fj_set_warnings(${name})
    set(config_home ${CMAKE_CURRENT_BINARY_DIR}/${name}_config)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 120
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${config_home}")
  endfunction()
  fj_add_qtest(fj_labelling_widget_tests labelling_widget_test.cpp)
endif()
