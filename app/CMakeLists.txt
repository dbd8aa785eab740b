# The two executables: dyret-cli (headless, always built) and dyret-workbench (GUI).
add_subdirectory(cli)
if(DYRET_BUILD_GUI)
  add_subdirectory(workbench)
endif()
