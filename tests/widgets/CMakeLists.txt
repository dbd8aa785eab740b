dyret_add_qtest(widgets_test SOURCES widgets_test.cpp LIBS dyret::widgets)
dyret_add_qtest(supervisor_panel_test SOURCES supervisor_panel_test.cpp LIBS dyret::widgets)
dyret_add_qtest(pareto_plot_test SOURCES pareto_plot_test.cpp LIBS dyret::widgets)
