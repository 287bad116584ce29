# parkbot_ui_rtk: the RTK panel (NTRIP caster, mountpoints, GGA, per-message table, relay rate,
# corrections alarm) on comms/gnss's RtkCorrectionsSession, and the record-a-boundary-by-driving
# controls on comms/station's BoundaryRecorder. No sockets here.
add_library(parkbot_ui_rtk STATIC
  rtcm_message_table_model.cpp
  rtk_panel.cpp
  boundary_recorder_widget.cpp
  ../include/parkbot/ui/rtk/rtcm_message_table_model.hpp
  ../include/parkbot/ui/rtk/rtk_panel.hpp
  ../include/parkbot/ui/rtk/boundary_recorder_widget.hpp
)
target_include_directories(parkbot_ui_rtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_rtk PUBLIC parkbot_comms parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_rtk PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_rtk)
