# parkbot_ui_live: supervising a robot live — readiness line, status panel, command panel with
# e-stop and hold-to-confirm buttons, connection widget, manual drive keys. Widgets only: the
# links, sessions and commands are comms::station's (ConnectionManager, RobotMonitor, Readiness,
# RunController, DemoController); trials go to the records library.
add_library(parkbot_ui_live STATIC
  hold_button.cpp
  readiness_bar.cpp
  status_panel.cpp
  command_panel.cpp
  connection_widget.cpp
  manual_drive_controller.cpp
  trial_recording.cpp
  capture_panel.cpp
  estop_key.cpp
  ../include/parkbot/ui/live/hold_button.hpp
  ../include/parkbot/ui/live/readiness_bar.hpp
  ../include/parkbot/ui/live/status_panel.hpp
  ../include/parkbot/ui/live/command_panel.hpp
  ../include/parkbot/ui/live/connection_widget.hpp
  ../include/parkbot/ui/live/manual_drive_controller.hpp
  ../include/parkbot/ui/live/trial_recording.hpp
  ../include/parkbot/ui/live/capture_panel.hpp
  ../include/parkbot/ui/live/estop_key.hpp
)
target_include_directories(parkbot_ui_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_live PUBLIC parkbot_comms parkbot_core parkbot_records Qt6::Widgets)
set_target_properties(parkbot_ui_live PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_live)
