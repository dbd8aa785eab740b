dyret_add_qtest(widgets_test SOURCES widgets_test.cpp LIBS dyret::widgets)
