# dyret_widgets: reusable Qt widgets that draw engine values. They own no threads and no engine
# state.
add_library(dyret_widgets STATIC
  robot_summary_widget.cpp
  robot_summary_widget.h
)
add_library(dyret::widgets ALIAS dyret_widgets)
dyret_configure_target(dyret_widgets)
set_target_properties(dyret_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(dyret_widgets PUBLIC dyret::engine Qt5::Widgets)
