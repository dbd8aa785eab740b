# Project-wide helpers: one place for the language level, warnings and test registration.

# C++20, warnings on and clean, optional sanitizers.
function(dyret_configure_target target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  # GCC 12 reports a false -Wrestrict inside libstdc++ for "literal" + std::string at -O2 and
  # above (GCC bugs 105329, 105651); nothing in our code is at fault.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(DYRET_ENABLE_ASAN)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# dyret_add_gtest(NAME SOURCES... [LIBS ...] [LABELS ...]): a GoogleTest executable whose tests
# CTest discovers; LABELS slow keeps them out of the quick `ctest -LE slow`.
function(dyret_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  dyret_configure_target(${name})
  target_link_libraries(${name} PRIVATE dyret::engine GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    DYRET_RESOURCE_DIR_FOR_TESTS="${DYRET_SOURCE_RESOURCE_DIR}")
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# dyret_add_qtest(NAME SOURCES... [LIBS ...]): a QtTest executable run by CTest (under xvfb-run in
# the test command, so QOpenGLWidget gets a real context).
function(dyret_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  dyret_configure_target(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE Qt5::Test ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    DYRET_RESOURCE_DIR_FOR_TESTS="${DYRET_SOURCE_RESOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  # The GUI tests share one X display (xvfb-run around ctest -j): a window shown by one test
  # takes the keyboard focus from another's, whose shortcuts then see no key.
  set_tests_properties(${name} PROPERTIES RESOURCE_LOCK x_display_keyboard_focus)
endfunction()
