cmake_minimum_required(VERSION 3.22)
project(dyret_workbench VERSION 0.1.0 DESCRIPTION "Gait and morphology workbench for the DyRET robot"
        LANGUAGES CXX)

option(DYRET_BUILD_GUI "Build the Qt workbench and the widget library" ON)
option(DYRET_BUILD_TESTS "Build the test suite" ON)
option(DYRET_ENABLE_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(DyretHelpers)

# Where the bundled robot, gaits and presets live: the source tree while developing, the
# installed share directory otherwise (engine/core/resource_paths.cpp looks in both).
set(DYRET_SOURCE_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
set(DYRET_INSTALL_RESOURCE_DIR "${CMAKE_INSTALL_DATADIR}/dyret-workbench/resources")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Bullet in single precision, through pkg-config (Debian's CMake config has relative paths).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
# PNG plots without a GUI stack (engine/raster): headers only, the libraries are loaded when a
# PNG is drawn.
pkg_check_modules(RSVG REQUIRED librsvg-2.0 cairo)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
# Derivative-free optimisation for `dyret-cli calibrate` (Nelder-Mead).
find_package(NLopt 2.7 REQUIRED)
# OpenMPI (Debian's libopenmpi-dev) for evaluations on a cluster; without it `--mpi` says so.
find_package(MPI COMPONENTS CXX QUIET)
option(DYRET_WITH_MPI "Evaluations over MPI (evolve --mpi)" ${MPI_CXX_FOUND})
# MuJoCo (Debian's libmujoco-dev) as the second physics engine (--physics mujoco).
# Found by its header and library: Debian's CMake config for it names a qhull include folder
# that libmujoco-dev does not pull in.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  set(mujoco_FOUND ON)
  file(STRINGS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" mujoco_version_line REGEX "define mjVERSION_HEADER")
  string(REGEX REPLACE ".*mjVERSION_HEADER[ ]+([0-9]+).*" "\\1" mujoco_VERSION "${mujoco_version_line}")
  add_library(dyret_mujoco INTERFACE)
  target_include_directories(dyret_mujoco SYSTEM INTERFACE "${MUJOCO_INCLUDE_DIR}")
  target_link_libraries(dyret_mujoco INTERFACE "${MUJOCO_LIBRARY}")
else()
  set(mujoco_FOUND OFF)
endif()
option(DYRET_WITH_MUJOCO "MuJoCo as a second physics engine" ${mujoco_FOUND})

# Recorded in every run's manifest.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                OUTPUT_VARIABLE DYRET_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DYRET_GIT_COMMIT)
  set(DYRET_GIT_COMMIT "unknown")
endif()
pkg_check_modules(URDFDOM_PC QUIET urdfdom)
set(DYRET_LIBRARY_VERSIONS "bullet ${BULLET_VERSION}, yaml-cpp ${yaml-cpp_VERSION}, urdfdom ${URDFDOM_PC_VERSION}, sqlite ${SQLite3_VERSION}, eigen ${Eigen3_VERSION}")
if(DYRET_WITH_MUJOCO)
  string(APPEND DYRET_LIBRARY_VERSIONS ", mujoco ${mujoco_VERSION}")
endif()

if(DYRET_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Svg Test)
endif()

add_subdirectory(engine)
if(DYRET_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(DYRET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

install(DIRECTORY resources/ DESTINATION "${DYRET_INSTALL_RESOURCE_DIR}")
if(DYRET_BUILD_GUI)
  install(FILES resources/desktop/dyret-workbench.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  install(FILES resources/desktop/dyret-workbench.svg
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
endif()
add_subdirectory(packaging)
