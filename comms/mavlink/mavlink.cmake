# Sources of comms/mavlink, the MAVLink 2 codec (pure C++, no Qt; docs/protocol.md), added to
# parkbot_comms. SHA-256 for message signing comes from OpenSSL.
find_package(OpenSSL REQUIRED)
target_sources(parkbot_comms PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/crc.cpp
  ${CMAKE_CURRENT_LIST_DIR}/message_info.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/signing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tlog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/statustext_chunks.cpp
)
target_link_libraries(parkbot_comms PUBLIC OpenSSL::Crypto nlohmann_json::nlohmann_json)
