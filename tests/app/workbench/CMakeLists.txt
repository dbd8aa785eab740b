dyret_add_qtest(main_window_test SOURCES main_window_test.cpp LIBS dyret_workbench_app)

# The real executable starts, shows the bundled robot and closes by itself with exit code 0.
add_test(NAME workbench_starts_and_quits
         COMMAND dyret-workbench --quit-after-ms 1500)
set_tests_properties(workbench_starts_and_quits PROPERTIES TIMEOUT 60)
