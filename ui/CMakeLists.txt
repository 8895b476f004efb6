# Qt 6 user interface libraries. fj_charts is built always (fingerjoint-cli eval draws its plots
# with it, headless); the GUI's widgets only with FJ_BUILD_GUI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts)
add_subdirectory(charts)
