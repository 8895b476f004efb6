add_subdirectory(cli)
if(FJ_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  add_subdirectory(gui)
endif()
