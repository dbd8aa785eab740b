add_library(dyret_workbench_app STATIC
  campaign_dock.cpp
  campaign_dock.h
  campaign_reader.cpp
  campaign_reader.h
  campaign_snapshot.h
  evolution_dock.cpp
  evolution_dock.h
  evolution_worker.cpp
  thread_priority.cpp
  evolution_worker.h
  editor_edit_command.cpp
  editor_edit_command.h
  main_window.cpp
  new_run_dialog.cpp
  panel_operator.cpp
  panel_operator.h
  robot_dock.cpp
  robot_dock.h
  robot_run_worker.cpp
  robot_run_worker.h
  new_run_dialog.h
  run_reader.cpp
  run_reader.h
  responsiveness_benchmark.cpp
  responsiveness_probe.cpp
  responsiveness_probe.h
  main_window.h
  metatypes.cpp
  metatypes.h
  run_file_summary.h
  simulation_worker.cpp
  simulation_worker.h
  terrain_dock.cpp
  terrain_dock.h
  terrain_worker.cpp
  terrain_worker.h
  transfer_worker.cpp
  transfer_worker.h
)
dyret_configure_target(dyret_workbench_app)
set_target_properties(dyret_workbench_app PROPERTIES AUTOMOC ON)
target_link_libraries(dyret_workbench_app PUBLIC dyret::widgets dyret::engine Qt5::Widgets Qt5::Svg)
target_compile_definitions(dyret_workbench_app PUBLIC DYRET_VERSION="${PROJECT_VERSION}")

add_executable(dyret-workbench main.cpp)
dyret_configure_target(dyret-workbench)
target_link_libraries(dyret-workbench PRIVATE dyret_workbench_app)
install(TARGETS dyret-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
