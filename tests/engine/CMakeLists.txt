dyret_add_gtest(engine_core_tests SOURCES
  core/content_digest_test.cpp
  core/format_test.cpp
  core/leg_test.cpp
  core/angles_test.cpp
  core/event_kind_test.cpp)

dyret_add_gtest(engine_model_tests SOURCES
  model/urdf_loader_test.cpp
  model/morphology_test.cpp
  model/servo_spec_test.cpp)

dyret_add_gtest(engine_kinematics_tests SOURCES
  kinematics/leg_kinematics_test.cpp
  kinematics/gait_analysis_test.cpp
  kinematics/robot_pose_test.cpp)

dyret_add_gtest(engine_gait_tests SOURCES
  gait/complexity_map_test.cpp
  gait/conservative_individual_test.cpp
  gait/foot_path_test.cpp
  gait/gait_fields_test.cpp
  gait/gait_planner_test.cpp
  gait/stance_speed_test.cpp
  gait/ground_height_test.cpp
  gait/leg_phases_test.cpp
  gait/looping_spline_test.cpp
  gait/wag_test.cpp)

if(DYRET_WITH_MUJOCO)
  dyret_add_gtest(engine_mujoco_tests SOURCES
    mujoco/mujoco_world_test.cpp)
  target_link_libraries(engine_mujoco_tests PRIVATE dyret_mujoco)
endif()

dyret_add_gtest(engine_io_tests SOURCES
  io/dyret_ros_format_test.cpp
  io/gait_file_test.cpp
  io/gait_file_errors_test.cpp
  io/gait_file_fuzz_test.cpp
  io/morphology_option_test.cpp
  io/robot_revision_file_test.cpp
  io/measurements_file_test.cpp
  io/calibration_file_test.cpp)

dyret_add_gtest(engine_sim_tests SOURCES
  sim/control_ticks_test.cpp
  sim/imu_model_test.cpp
  sim/physics_world_test.cpp
  sim/servo_model_test.cpp
  sim/rigid_bodies_test.cpp
  sim/surface_test.cpp
  sim/depth_camera_test.cpp
  sim/course_test.cpp
  sim/course_ground_test.cpp
  sim/terrain_test.cpp)

dyret_add_gtest(engine_eval_tests SOURCES
  eval/batch_evaluator_test.cpp
  eval/evaluation_test.cpp
  eval/live_simulation_test.cpp
  eval/objectives_test.cpp
  eval/protocol_runner_test.cpp
  eval/step_convergence_test.cpp
  eval/terrain_sensing_test.cpp
  eval/physics_settings_comparison_test.cpp
  eval/fidelity_test.cpp
  eval/foot_trace_test.cpp
  eval/calibration_fit_test.cpp
  eval/protocol_test.cpp
  eval/cross_engine_test.cpp)

dyret_add_gtest(engine_eval_memory_tests LABELS slow SOURCES
  eval/evaluation_memory_test.cpp)

dyret_add_gtest(engine_gait_pose_tests SOURCES
  gait/start_pose_adjuster_test.cpp)

dyret_add_gtest(engine_io_surface_tests SOURCES
  io/course_file_test.cpp
  io/surface_file_test.cpp)

dyret_add_gtest(engine_evo_tests SOURCES
  evo/dyret_genome_test.cpp
  evo/evaluation_order_test.cpp
  evo/evolution_run_test.cpp
  evo/experiment_fields_test.cpp
  evo/experiment_test.cpp
  evo/evaluation_backend_test.cpp
  evo/nsga2_test.cpp
  evo/objectives_space_test.cpp)

dyret_add_gtest(engine_stats_tests SOURCES
  stats/discriminant_test.cpp
  stats/nonparametric_test.cpp
  stats/paired_difference_test.cpp)

dyret_add_gtest(engine_terrain_tests SOURCES
  terrain/plane_fit_roughness_test.cpp
  terrain/force_hardness_test.cpp
  terrain/cot_map_model_test.cpp
  terrain/adaptation_step_test.cpp)

dyret_add_gtest(engine_adaptation_loop_tests SOURCES
  adaptation/adaptation_loop_test.cpp
  adaptation/course_comparison_test.cpp)

# 75 walks of the robot (18.5 s here, alone).
dyret_add_gtest(engine_adaptation_tests LABELS slow SOURCES
  adaptation/baseline_test.cpp)

dyret_add_gtest(engine_store_tests LIBS SQLite::SQLite3 SOURCES
  store/baseline_store_test.cpp
  store/reevaluation_test.cpp
  store/engine_transfer_test.cpp
  store/run_checks_test.cpp
  store/run_session_test.cpp
  store/run_store_test.cpp
  io/experiment_config_test.cpp
  io/experiment_overrides_test.cpp
  io/campaign_file_test.cpp
  io/json_reports_test.cpp)

dyret_add_gtest(engine_hw_protocol_tests SOURCES
  hw/dynamixel_protocol_test.cpp
  hw/emulated_imu_test.cpp
  hw/emulated_servo_bus_test.cpp
  io/operator_script_test.cpp
  hw/pose_stream_test.cpp
  hw/protocol_fuzz_test.cpp
  hw/rosserial_protocol_test.cpp
  hw/xsens_protocol_test.cpp)

dyret_add_gtest(engine_hw_robot_tests SOURCES
  hw/emulated_devices_test.cpp
  hw/emulated_robot_test.cpp
  hw/supervisor_test.cpp)

# The engine's modules include only the modules their README.md allows (no cycles).
add_test(NAME engine_module_order
         COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_module_order.cmake)

# The MPI messages' wire format (no MPI needed).
dyret_add_gtest(engine_mpi_tests SOURCES
  mpi/evaluation_messages_test.cpp)

# Campaigns of runs: folders, running and resuming at any job count, status and report.
dyret_add_gtest(engine_campaign_tests SOURCES
  campaign/campaign_test.cpp
  campaign/campaign_reevaluation_test.cpp)
