# These tests run the real dyret-cli binary and check its output, exit codes and files.
# dyret_add_cli_test(NAME SOURCES... [LIBS ...] [LABELS ...]): a GoogleTest executable that knows
# where dyret-cli is (DYRET_CLI_PATH) and is built after it.
function(dyret_add_cli_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  dyret_add_gtest(${name} SOURCES ${ARG_SOURCES} LIBS nlohmann_json::nlohmann_json ${ARG_LIBS}
                  LABELS ${ARG_LABELS})
  target_compile_definitions(${name} PRIVATE DYRET_CLI_PATH="$<TARGET_FILE:dyret-cli>")
  add_dependencies(${name} dyret-cli)
endfunction()

dyret_add_cli_test(cli_tests SOURCES cli_test.cpp)
dyret_add_cli_test(cli_run_tests SOURCES run_commands_test.cpp)
# Run files: one writer, read-only storage, bad values.
dyret_add_cli_test(cli_run_integrity_tests SOURCES run_integrity_test.cpp LIBS SQLite::SQLite3)

# Slow: a whole benchmark run (about 80 s).
dyret_add_cli_test(cli_bench_tests SOURCES bench_command_test.cpp LABELS slow)
# Slow: whole dyret runs, killed and resumed, and the P3 preset end to end.
dyret_add_cli_test(cli_run_slow_tests SOURCES run_commands_slow_test.cpp LABELS slow)
# Slow: supervised evolution against the emulated robot (robot-emulator + evolve --backend
# hardware), whole robot runs in lockstep.
dyret_add_cli_test(cli_hardware_tests SOURCES hardware_run_test.cpp LIBS SQLite::SQLite3
                   LABELS slow)
# Slow: the kill campaign, every write point and random signals, each resumed to the same run.
dyret_add_cli_test(cli_kill_campaign_tests SOURCES run_kill_campaign_test.cpp LABELS slow)
# Slow: evolve and resume --mpi under a real mpirun at 2 and 3 ranks, and a killed job resumed.
if(DYRET_WITH_MPI)
  dyret_add_cli_test(cli_mpi_tests SOURCES mpi_run_test.cpp LIBS SQLite::SQLite3 LABELS slow)
  target_compile_definitions(cli_mpi_tests PRIVATE DYRET_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# Campaigns of runs: run, status, report, bad input; the kill test and a preset are slow.
dyret_add_cli_test(cli_campaign_tests SOURCES campaign_commands_test.cpp)
dyret_add_cli_test(cli_campaign_slow_tests SOURCES campaign_commands_slow_test.cpp LABELS slow)
# Terrain (P6): bad input; a baseline of two boxes and its map end to end is slow.
dyret_add_cli_test(cli_terrain_tests SOURCES terrain_commands_test.cpp)
dyret_add_cli_test(cli_terrain_slow_tests SOURCES terrain_commands_slow_test.cpp LABELS slow)
