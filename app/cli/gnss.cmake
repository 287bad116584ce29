# Subcommands of the gnss area: gnss decode, rtcm stats, ntrip.
target_sources(parkbot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cmd_gnss.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_rtcm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_ntrip.cpp
)
