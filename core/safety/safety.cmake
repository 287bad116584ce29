# Sources of the safety checks (core/safety), added to parkbot_core.
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/geofence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/safety_monitors.cpp
)
