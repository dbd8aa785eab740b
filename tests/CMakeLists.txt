# Tests mirror the source tree: tests/engine/<module>/<file>_test.cpp tests engine/<module>/<file>.cpp.
add_subdirectory(engine)
add_subdirectory(app)
