# Sources of the localisation (core/localization), added to parkbot_core.
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/sensor_samples.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ekf_localizer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/two_fix_dead_reckoning.cpp
)
