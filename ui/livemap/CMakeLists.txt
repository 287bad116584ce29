# parkbot_ui_livemap: what a live run (or its replay) shows: the robot, trail, coverage and
# detection layers on the map, the camera panel and the messages panel. Fed through slots
# with plain values; no sockets, no SQL.
add_library(parkbot_ui_livemap STATIC
  detection_outcome.cpp
  robot_layer.cpp
  incremental_polyline_lod.cpp
  trail_layer.cpp
  coverage_layer.cpp
  detection_layer.cpp
  camera_panel.cpp
  message_log_model.cpp
  messages_panel.cpp
  ../include/parkbot/ui/livemap/detection_outcome.hpp
  ../include/parkbot/ui/livemap/robot_layer.hpp
  ../include/parkbot/ui/livemap/incremental_polyline_lod.hpp
  ../include/parkbot/ui/livemap/trail_layer.hpp
  ../include/parkbot/ui/livemap/coverage_layer.hpp
  ../include/parkbot/ui/livemap/detection_layer.hpp
  ../include/parkbot/ui/livemap/camera_panel.hpp
  ../include/parkbot/ui/livemap/message_log_model.hpp
  ../include/parkbot/ui/livemap/messages_panel.hpp
)
target_include_directories(parkbot_ui_livemap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_livemap PUBLIC parkbot_ui_map parkbot_core Qt6::Widgets Qt6::Charts)
set_target_properties(parkbot_ui_livemap PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_livemap)
