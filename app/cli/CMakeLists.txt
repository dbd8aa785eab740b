add_executable(dyret-cli
  main.cpp
  cli_support.cpp
  gait_commands.cpp
  ik_command.cpp
  model_command.cpp
  evaluate_command.cpp
  fidelity_command.cpp
  calibrate_command.cpp
  bench_command.cpp
  physics_settings_report.cpp
  hardware_options.cpp
  mpi_option.cpp
  mpi_bench.cpp
  robot_emulator_command.cpp
  run_commands.cpp
  campaign_commands.cpp
  campaign_output.cpp
  comparison_output.cpp
  terminal_operator.cpp
  statistics_commands.cpp
  terrain_adaptation_commands.cpp
  terrain_commands.cpp
  run_plot.cpp
)
dyret_configure_target(dyret-cli)
target_link_libraries(dyret-cli PRIVATE dyret::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
if(DYRET_WITH_MPI)
  target_link_libraries(dyret-cli PRIVATE dyret::engine_mpi)
endif()
target_compile_definitions(dyret-cli PRIVATE DYRET_VERSION="${PROJECT_VERSION}")
install(TARGETS dyret-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
