# dyret_widgets: reusable Qt widgets that draw engine values. They own no threads and no engine
# state.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)

# Qwt has no CMake config on Debian: its library is in /usr/lib, not the multiarch folder.
find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt REQUIRED)
find_library(QWT_LIBRARY NAMES qwt-qt5 REQUIRED)
add_library(Qwt::Qwt UNKNOWN IMPORTED)
set_target_properties(Qwt::Qwt PROPERTIES IMPORTED_LOCATION "${QWT_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${QWT_INCLUDE_DIR}")

add_library(dyret_widgets STATIC
  cot_heat_map.cpp
  feasibility_panel.cpp
  pareto_plot.cpp
  pareto_plot_data.cpp
  gait_panel.cpp
  morphology_panel.cpp
  orbit_camera.cpp
  robot_summary_widget.cpp
  robot_view.cpp
  shaded_points.cpp
  spline_editor.cpp
  supervisor_panel.cpp
  terrain_features_plot.cpp
)
add_library(dyret::widgets ALIAS dyret_widgets)
dyret_configure_target(dyret_widgets)
set_target_properties(dyret_widgets PROPERTIES AUTOMOC ON)
# Qwt 6.1's headers are not valid C++20 (a template-id destructor): the files that include
# them are compiled as C++17.
set_source_files_properties(pareto_plot.cpp shaded_points.cpp terrain_features_plot.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(dyret_widgets PUBLIC dyret::engine Qt5::Widgets Qt5::OpenGL Qt5::Svg OpenGL::GL
                      PRIVATE Qwt::Qwt)
