# Sources of the path follower (core/guidance), added to parkbot_core.
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/path_follower.cpp
)
