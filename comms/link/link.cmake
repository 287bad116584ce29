# comms/link: transports (UDP, TCP, serial) on a worker thread each, the MAVLink link and
# its statistics. Added to parkbot_comms (headers listed for AUTOMOC).
set(_pb_link_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/link)
target_sources(parkbot_comms PRIVATE
  ${_pb_link_inc}/transport.hpp
  ${_pb_link_inc}/udp_transport.hpp
  ${_pb_link_inc}/tcp_transport.hpp
  ${_pb_link_inc}/serial_transport.hpp
  ${_pb_link_inc}/link_statistics.hpp
  ${_pb_link_inc}/mavlink_link.hpp
  ${_pb_link_inc}/signing_keys.hpp
  ${CMAKE_CURRENT_LIST_DIR}/udp_transport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tcp_transport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serial_transport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mavlink_link.cpp
  ${CMAKE_CURRENT_LIST_DIR}/signing_keys.cpp
)
