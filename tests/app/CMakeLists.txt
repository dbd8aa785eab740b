add_subdirectory(cli)
if(DYRET_BUILD_GUI)
  add_subdirectory(workbench)
endif()
