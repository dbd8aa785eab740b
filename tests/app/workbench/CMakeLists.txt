dyret_add_qtest(main_window_test SOURCES main_window_test.cpp LIBS dyret_workbench_app)

# The real executable starts, shows the bundled robot and closes by itself with exit code 0.
add_test(NAME workbench_starts_and_quits
         COMMAND dyret-workbench --quit-after-ms 1500)
set_tests_properties(workbench_starts_and_quits PROPERTIES TIMEOUT 60)

# A script can open a gait and capture the whole window.
add_test(NAME workbench_screenshot
         COMMAND dyret-workbench --gait ${DYRET_SOURCE_RESOURCE_DIR}/gaits/p2-base.yaml
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/workbench.png --after-ms 1500)
set_tests_properties(workbench_screenshot PROPERTIES TIMEOUT 60)
add_test(NAME workbench_rejects_a_bad_gait_file
         COMMAND dyret-workbench --gait /nonexistent.yaml --screenshot x.png)
set_tests_properties(workbench_rejects_a_bad_gait_file PROPERTIES WILL_FAIL TRUE TIMEOUT 60)
