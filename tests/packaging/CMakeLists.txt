add_test(NAME package_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
