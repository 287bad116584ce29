# comms/station: station logic above the protocols, shared by the parkbot command and the
# station GUI (a whole trial, the simulated robot as a child process). Added to parkbot_comms.
set(_pb_station_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/station)
target_sources(parkbot_comms PRIVATE
  ${_pb_station_inc}/trial_supervisor.hpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_supervisor.cpp
  ${_pb_station_inc}/onboard_process.hpp
  ${CMAKE_CURRENT_LIST_DIR}/onboard_process.cpp
)
