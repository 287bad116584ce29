# comms/station: station logic above the protocols, shared by the parkbot command and the
# station GUI (a whole trial, the simulated robot as a child process). Added to parkbot_comms.
set(_pb_station_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/station)
target_sources(parkbot_comms PRIVATE
  ${_pb_station_inc}/trial_supervisor.hpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_supervisor.cpp
  ${_pb_station_inc}/onboard_process.hpp
  ${CMAKE_CURRENT_LIST_DIR}/onboard_process.cpp
  ${_pb_station_inc}/robot_preparation.hpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_preparation.cpp
  ${_pb_station_inc}/connection_manager.hpp
  ${CMAKE_CURRENT_LIST_DIR}/connection_manager.cpp
  ${_pb_station_inc}/robot_monitor.hpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_monitor.cpp
  ${_pb_station_inc}/readiness.hpp
  ${CMAKE_CURRENT_LIST_DIR}/readiness.cpp
  ${_pb_station_inc}/robot_copy_planner.hpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_copy_planner.cpp
  ${_pb_station_inc}/run_controller.hpp
  ${CMAKE_CURRENT_LIST_DIR}/run_controller.cpp
  ${_pb_station_inc}/demo_controller.hpp
  ${CMAKE_CURRENT_LIST_DIR}/demo_controller.cpp
  ${_pb_station_inc}/live_station.hpp
  ${CMAKE_CURRENT_LIST_DIR}/live_station.cpp
  ${_pb_station_inc}/capture_controller.hpp
  ${CMAKE_CURRENT_LIST_DIR}/capture_controller.cpp
  ${_pb_station_inc}/boundary_recorder.hpp
  ${CMAKE_CURRENT_LIST_DIR}/boundary_recorder.cpp
)
