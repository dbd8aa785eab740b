# dyret_widgets: reusable Qt widgets that draw engine values. They own no threads and no engine
# state.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)

add_library(dyret_widgets STATIC
  feasibility_panel.cpp
  gait_panel.cpp
  morphology_panel.cpp
  orbit_camera.cpp
  robot_summary_widget.cpp
  robot_view.cpp
  spline_editor.cpp
)
add_library(dyret::widgets ALIAS dyret_widgets)
dyret_configure_target(dyret_widgets)
set_target_properties(dyret_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(dyret_widgets PUBLIC dyret::engine Qt5::Widgets Qt5::OpenGL OpenGL::GL)
