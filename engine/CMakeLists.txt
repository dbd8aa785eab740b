# dyret_engine: everything the workbench does, with no Qt at all (not even QtCore).
add_library(dyret_engine STATIC)
add_library(dyret::engine ALIAS dyret_engine)
dyret_configure_target(dyret_engine)

target_sources(dyret_engine PRIVATE
  core/content_digest.cpp
  core/event_kind.cpp
  core/format.cpp
  core/leg.cpp
  core/parallel_for.cpp
  core/process_identity.cpp
  core/process_memory.cpp
  core/resource_paths.cpp
  core/text_file.cpp
  model/morphology.cpp
  model/robot_model.cpp
  model/urdf_loader.cpp
  kinematics/gait_analysis.cpp
  kinematics/leg_kinematics.cpp
  kinematics/robot_ik.cpp
  kinematics/robot_pose.cpp
  gait/complexity_map.cpp
  gait/conservative_individual.cpp
  gait/foot_path.cpp
  gait/gait_fields.cpp
  gait/gait_params.cpp
  gait/gait_planner.cpp
  gait/ground_height.cpp
  gait/leg_phases.cpp
  gait/stance_speed.cpp
  gait/start_pose_adjuster.cpp
  gait/looping_spline.cpp
  gait/wag.cpp
  io/dyret_ros_format.cpp
  io/gait_file.cpp
  io/json_reports.cpp
  io/calibration_file.cpp
  io/gait_robot.cpp
  io/measurements_file.cpp
  io/morphology_option.cpp
  io/robot_revision_file.cpp
  io/strict_yaml.cpp
  io/surface_file.cpp
  io/course_file.cpp
  io/svg_plot.cpp
  sim/course.cpp
  sim/course_ground.cpp
  sim/depth_camera.cpp
  sim/imu_model.cpp
  sim/bullet_world.cpp
  sim/physics_engine.cpp
  sim/physics_world.cpp
  sim/rigid_bodies.cpp
  sim/servo_loop.cpp
  sim/control_ticks.cpp
  sim/servo_commands.cpp
  sim/world_ground.cpp
  sim/sensor_suite.cpp
  sim/servo_model.cpp
  sim/sim_fields.cpp
  eval/live_simulation.cpp
  sim/surface.cpp
  sim/terrain.cpp
  eval/batch_evaluator.cpp
  eval/environment_fields.cpp
  eval/evaluation.cpp
  eval/terrain_reading.cpp
  eval/terrain_sensing.cpp
  eval/calibration.cpp
  eval/calibration_fit.cpp
  eval/fall_rule.cpp
  eval/foot_trace.cpp
  eval/fidelity.cpp
  eval/measured_walks.cpp
  eval/objectives.cpp
  eval/protocol.cpp
  eval/protocol_runner.cpp
  eval/robot_revision.cpp
  eval/simulation_backend.cpp
  eval/simulation_benchmark.cpp
  eval/step_convergence.cpp
  eval/physics_settings_comparison.cpp
  eval/physics_factory.cpp
  eval/cross_engine.cpp
  eval/engine_benchmark.cpp
  mpi/evaluation_messages.cpp
  evo/dyret_genome.cpp
  evo/evaluation_backend.cpp
  evo/evaluation_order.cpp
  evo/evolution_run.cpp
  evo/experiment.cpp
  evo/experiment_fields.cpp
  evo/nsga2.cpp
  evo/objectives_space.cpp
  evo/test_problems.cpp
  io/experiment_config.cpp
  io/emulator_faults_file.cpp
  io/experiment_overrides.cpp
  io/operator_script.cpp
  hw/actuator_board.cpp
  hw/byte_link.cpp
  hw/dynamixel_protocol.cpp
  hw/emulated_imu.cpp
  hw/emulated_servo.cpp
  hw/emulated_servo_bus.cpp
  robot_run/hardware_backend.cpp
  hw/hardware_robot.cpp
  hw/imu_client.cpp
  robot_run/interrupted_attempts.cpp
  hw/mx_control_table.cpp
  hw/mx_items.cpp
  hw/pose_stream.cpp
  hw/pseudo_terminal.cpp
  hw/robot_emulator.cpp
  hw/robot_pose_scene.cpp
  hw/rosserial_protocol.cpp
  hw/safety_gates.cpp
  hw/servo_bus.cpp
  hw/simulated_robot.cpp
  hw/supervisor.cpp
  hw/xsens_protocol.cpp
  store/individual_export.cpp
  store/run_json.cpp
  raster/svg_to_png.cpp
  stats/nonparametric.cpp
  stats/paired_difference.cpp
  stats/discriminant.cpp
  terrain/plane_fit_roughness.cpp
  terrain/force_hardness.cpp
  terrain/cot_map_model.cpp
  terrain/adaptation_step.cpp
  io/campaign_file.cpp
  campaign/campaign_folder.cpp
  campaign/campaign_plots.cpp
  campaign/campaign_reevaluation.cpp
  campaign/campaign_report.cpp
  campaign/campaign_runner.cpp
  campaign/campaign_status.cpp
  store/reevaluation.cpp
  store/engine_transfer.cpp
  store/run_comparison.cpp
  store/run_report_builder.cpp
  store/run_session.cpp
  store/crash_points.cpp
  store/run_checks.cpp
  store/run_store.cpp
  store/baseline_store.cpp
  adaptation/adaptation_loop.cpp
  adaptation/baseline.cpp
  adaptation/course_comparison.cpp
  adaptation/course_walker.cpp
)

# Includes are rooted at the repository: #include "engine/model/robot_model.h".
target_include_directories(dyret_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(dyret_engine
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model yaml-cpp nlohmann_json::nlohmann_json PkgConfig::BULLET Threads::Threads SQLite::SQLite3 NLopt::nlopt ${CMAKE_DL_LIBS})
# librsvg and cairo: their headers only (engine/raster loads them when a PNG is drawn).
target_include_directories(dyret_engine PRIVATE ${RSVG_INCLUDE_DIRS})
target_compile_definitions(dyret_engine PRIVATE
  DYRET_SOURCE_RESOURCE_DIR="${DYRET_SOURCE_RESOURCE_DIR}"
  DYRET_INSTALL_RESOURCE_DIR="${DYRET_INSTALL_RESOURCE_DIR}")
# The build's identity changes with every commit. It is compiled in a target of its own: the
# Makefile generator rebuilds every object of a target whose flags change, so on the engine's
# own target a new commit would recompile the whole engine.
add_library(dyret_build_info OBJECT core/build_info.cpp)
dyret_configure_target(dyret_build_info)
target_include_directories(dyret_build_info PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(dyret_build_info PRIVATE
  DYRET_VERSION="${PROJECT_VERSION}"
  DYRET_GIT_COMMIT="${DYRET_GIT_COMMIT}"
  DYRET_LIBRARY_VERSIONS="${DYRET_LIBRARY_VERSIONS}")
target_sources(dyret_engine PRIVATE $<TARGET_OBJECTS:dyret_build_info>)

# MuJoCo, the second physics engine (engine/mujoco), where the build has it.
if(DYRET_WITH_MUJOCO)
  target_sources(dyret_engine PRIVATE mujoco/mjcf_writer.cpp mujoco/mujoco_world.cpp)
  target_link_libraries(dyret_engine PRIVATE dyret_mujoco)
  target_compile_definitions(dyret_engine PUBLIC DYRET_WITH_MUJOCO=1)
endif()

# dyret_engine_mpi: rank 0's MPI backend and the evaluating ranks' loop (needs OpenMPI).
if(DYRET_WITH_MPI)
  add_library(dyret_engine_mpi STATIC mpi/mpi_evaluation.cpp)
  add_library(dyret::engine_mpi ALIAS dyret_engine_mpi)
  dyret_configure_target(dyret_engine_mpi)
  target_link_libraries(dyret_engine_mpi PUBLIC dyret::engine MPI::MPI_CXX)
  target_compile_definitions(dyret_engine_mpi PUBLIC DYRET_WITH_MPI=1)
endif()
