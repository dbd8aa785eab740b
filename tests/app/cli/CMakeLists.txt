# Runs the real dyret-cli binary and checks its output and exit codes.
dyret_add_gtest(cli_tests SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_tests dyret-cli)

dyret_add_gtest(cli_run_tests SOURCES run_commands_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_run_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_run_tests dyret-cli)

# Whole dyret runs, killed and resumed, and the P3 preset end to end (slow).
dyret_add_gtest(cli_run_slow_tests SOURCES run_commands_slow_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS slow)
target_compile_definitions(cli_run_slow_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_run_slow_tests dyret-cli)

# Supervised evolution against the emulated robot (robot-emulator + evolve --backend hardware;
# slow: whole robot runs in lockstep).
dyret_add_gtest(cli_hardware_tests SOURCES hardware_run_test.cpp
                LIBS nlohmann_json::nlohmann_json SQLite::SQLite3 LABELS slow)
target_compile_definitions(cli_hardware_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_hardware_tests dyret-cli)

# Run files: one writer, read-only storage, bad values (quick).
dyret_add_gtest(cli_run_integrity_tests SOURCES run_integrity_test.cpp
                LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(cli_run_integrity_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_run_integrity_tests dyret-cli)

# The kill campaign: every write point and random signals, each resumed to the same run (slow).
dyret_add_gtest(cli_kill_campaign_tests SOURCES run_kill_campaign_test.cpp
                LIBS nlohmann_json::nlohmann_json LABELS slow)
target_compile_definitions(cli_kill_campaign_tests PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
add_dependencies(cli_kill_campaign_tests dyret-cli)
