# Qt 6 in this directory too: fj_ui's embedded resources (translations) link Qt targets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(fingerjoint main.cpp)
target_link_libraries(fingerjoint PRIVATE fj_ui)
set_target_properties(fingerjoint PROPERTIES AUTOMOC ON)
fj_set_warnings(fingerjoint)
install(TARGETS fingerjoint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
