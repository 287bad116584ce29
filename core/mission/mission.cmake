# Sources of the mission logic (core/mission), added to parkbot_core.
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mission_state_machine.cpp
)
