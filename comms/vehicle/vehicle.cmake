# comms/vehicle: MAVLink protocol endpoints (heartbeat, commands, mission/fence transfer,
# ...) and the station/robot sessions built from them. Added to parkbot_comms (headers
# listed for AUTOMOC).
set(_pb_vehicle_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/vehicle)
target_sources(parkbot_comms PRIVATE
  ${_pb_vehicle_inc}/mav_enums.hpp
  ${_pb_vehicle_inc}/heartbeat_service.hpp
  ${_pb_vehicle_inc}/command_sender.hpp
  ${_pb_vehicle_inc}/command_receiver.hpp
  ${_pb_vehicle_inc}/mission_items.hpp
  ${_pb_vehicle_inc}/mission_server.hpp
  ${_pb_vehicle_inc}/mission_client.hpp
  ${_pb_vehicle_inc}/stream_rates.hpp
  ${_pb_vehicle_inc}/robot_endpoint.hpp
  ${_pb_vehicle_inc}/vehicle_session.hpp
  ${_pb_vehicle_inc}/vehicle_directory.hpp
  ${_pb_vehicle_inc}/image_transfer.hpp
  ${CMAKE_CURRENT_LIST_DIR}/image_transfer.cpp
  ${_pb_vehicle_inc}/param_protocol.hpp
  ${CMAKE_CURRENT_LIST_DIR}/param_protocol.cpp
  ${_pb_vehicle_inc}/rtcm_relay.hpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm_relay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stream_rates.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_endpoint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vehicle_session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vehicle_directory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mav_enums.cpp
  ${CMAKE_CURRENT_LIST_DIR}/heartbeat_service.cpp
  ${CMAKE_CURRENT_LIST_DIR}/command_sender.cpp
  ${CMAKE_CURRENT_LIST_DIR}/command_receiver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mission_items.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mission_server.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mission_client.cpp
  ${_pb_vehicle_inc}/field_fence.hpp
  ${CMAKE_CURRENT_LIST_DIR}/field_fence.cpp
  ${_pb_vehicle_inc}/planner_parameters.hpp
  ${CMAKE_CURRENT_LIST_DIR}/planner_parameters.cpp
  ${_pb_vehicle_inc}/manual_control.hpp
  ${CMAKE_CURRENT_LIST_DIR}/manual_control.cpp
)
