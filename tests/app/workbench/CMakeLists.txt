dyret_add_qtest(main_window_test SOURCES main_window_test.cpp LIBS dyret_workbench_app)
dyret_add_qtest(new_run_dialog_test SOURCES new_run_dialog_test.cpp LIBS dyret_workbench_app)
dyret_add_qtest(evolution_dock_test SOURCES evolution_dock_test.cpp LIBS dyret_workbench_app SQLite::SQLite3)
dyret_add_qtest(robot_dock_test SOURCES robot_dock_test.cpp LIBS dyret_workbench_app)
dyret_add_qtest(campaign_dock_test SOURCES campaign_dock_test.cpp LIBS dyret_workbench_app)
dyret_add_qtest(terrain_dock_test SOURCES terrain_dock_test.cpp LIBS dyret_workbench_app)

# The real executable starts, shows the bundled robot and closes by itself with exit code 0.
add_test(NAME workbench_starts_and_quits
         COMMAND dyret-workbench --quit-after-ms 1500)
set_tests_properties(workbench_starts_and_quits PROPERTIES TIMEOUT 60)

# A script can open a gait and capture the whole window.
add_test(NAME workbench_screenshot
         COMMAND dyret-workbench --gait ${DYRET_SOURCE_RESOURCE_DIR}/gaits/p2-base.yaml
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/workbench.png --after-ms 1500)
set_tests_properties(workbench_screenshot PROPERTIES TIMEOUT 60)
# A bad gait file: exit code 2 and a message that names the file.
add_test(NAME workbench_rejects_a_bad_gait_file
         COMMAND sh -c "out=$(\"$1\" --gait /nonexistent.yaml --screenshot x.png 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q '/nonexistent.yaml: no such file'"
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_a_bad_gait_file PROPERTIES TIMEOUT 60)
# A robot revision that does not exist: exit code 2 and a message that names the option.
add_test(NAME workbench_rejects_an_unknown_robot
         COMMAND sh -c "out=$(\"$1\" --robot nope --screenshot x.png 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -- \"--robot: 'nope'\""
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_an_unknown_robot PROPERTIES TIMEOUT 60)
# A calibration fitted on another robot than the one simulated is refused before any window.
add_test(NAME workbench_rejects_a_calibration_of_another_robot
         COMMAND sh -c "f=\"$(mktemp)\"; printf 'format: dyret-calibration/1\\nrobot: dyret-2019\\n' > \"$f\"; out=$(\"$1\" --robot dyret-2018 --calibration \"$f\" --screenshot x.png 2>&1); rc=$?; rm -f \"$f\"; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'fitted on dyret-2019, not on dyret-2018'"
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_a_calibration_of_another_robot PROPERTIES TIMEOUT 60)
# A folder that is no campaign: exit code 2 and a message that names it.
add_test(NAME workbench_rejects_a_folder_that_is_no_campaign
         COMMAND sh -c "out=$(\"$1\" --campaign /nonexistent --screenshot x.png 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -- '--campaign: /nonexistent: no such campaign folder'"
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_a_folder_that_is_no_campaign PROPERTIES TIMEOUT 60)
# An unknown course, or a baseline that is no baseline: exit code 2 and a message that names it.
add_test(NAME workbench_rejects_an_unknown_course
         COMMAND sh -c "out=$(\"$1\" --course moon --screenshot x.png 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -- \"--course: 'moon' is neither a bundled course\""
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_an_unknown_course PROPERTIES TIMEOUT 60)
add_test(NAME workbench_rejects_a_bad_baseline
         COMMAND sh -c "out=$(\"$1\" --baseline /nonexistent.db --screenshot x.png 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -- '--baseline: .*/nonexistent.db'"
                 sh $<TARGET_FILE:dyret-workbench>)
set_tests_properties(workbench_rejects_a_bad_baseline PROPERTIES TIMEOUT 60)
