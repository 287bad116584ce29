# parkbot_ui_security: link security for the operator: the MAVLink signing key dialog (create,
# show, save, attach) and the signed / rejected-frames indicator. Keys through comms/link.
add_library(parkbot_ui_security STATIC
  signing_dialog.cpp
  signing_status_indicator.cpp
  ../include/parkbot/ui/security/signing_dialog.hpp
  ../include/parkbot/ui/security/signing_status_indicator.hpp
)
target_include_directories(parkbot_ui_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_security PUBLIC parkbot_comms parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_security PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_security)
