add_subdirectory(cli)
if(FJ_BUILD_GUI)
  add_subdirectory(gui)
endif()
