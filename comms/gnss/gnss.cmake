# Sources of comms/gnss, added to parkbot_comms. The parsers (nmea, ubx, rtcm3, rtcm2, splitter, epoch
# assembler, fragments, diagnostics, relay, ntrip_protocol) are pure C++; rtcm_json, the receiver
# driver, the NTRIP client and the base-station source are the Qt part (their headers are listed for AUTOMOC).
set(_pb_gnss_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/gnss)
target_sources(parkbot_comms PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/fix_class.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nmea.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ubx.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm3.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm2.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stream_splitter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/epoch_assembler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm_diagnostics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm_fragments.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ntrip_protocol.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rtcm_relay.cpp
  ${_pb_gnss_inc}/gnss_receiver.hpp
  ${CMAKE_CURRENT_LIST_DIR}/gnss_receiver.cpp
  ${_pb_gnss_inc}/ntrip_client.hpp
  ${CMAKE_CURRENT_LIST_DIR}/ntrip_client.cpp
  ${_pb_gnss_inc}/base_station_source.hpp
  ${CMAKE_CURRENT_LIST_DIR}/base_station_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/corrections_alarm.cpp
  ${_pb_gnss_inc}/rtk_corrections_session.hpp
  ${CMAKE_CURRENT_LIST_DIR}/rtk_corrections_session.cpp
)
