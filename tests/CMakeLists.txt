# Tests mirror the source tree: tests/engine/<module>/<file>_test.cpp tests engine/<module>/<file>.cpp.
add_subdirectory(engine)
add_subdirectory(app)
if(DYRET_BUILD_GUI)
  add_subdirectory(widgets)
endif()
