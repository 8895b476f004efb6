# The 3D view renders only with a display (Debian's VTK has no EGL/OSMesa): run it under
# xvfb-run (packages xvfb, xauth, libgl1-mesa-dri; Mesa's llvmpipe renders).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run)
add_executable(view3d_widget_test view3d_widget_test.cpp)
set_target_properties(view3d_widget_test PROPERTIES AUTOMOC ON)
target_link_libraries(view3d_widget_test PRIVATE fj_view3d Qt6::Widgets Qt6::Test)
fj_set_warnings(view3d_widget_test)
if(XVFB_RUN)
  add_test(NAME view3d_widget_test
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:view3d_widget_test>)
  set_tests_properties(view3d_widget_test PROPERTIES
    ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb;FJ_VIEW3D_SNAPSHOT=${CMAKE_CURRENT_BINARY_DIR}/view3d.png"
    TIMEOUT 300)
else()
  message(WARNING "xvfb-run not found (package xvfb): view3d_widget_test is not registered")
endif()
