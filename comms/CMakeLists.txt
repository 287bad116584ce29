# parkbot_comms: MAVLink 2 codec and GNSS parsers (pure C++, no Qt), link transports
# and protocol endpoints (QtNetwork, QtSerialPort).
add_library(parkbot_comms STATIC
  link/link_url.cpp
)
add_library(Parkbot::comms ALIAS parkbot_comms)
target_include_directories(parkbot_comms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_comms PUBLIC parkbot_core Qt6::Core Qt6::Network Qt6::SerialPort)
parkbot_set_warnings(parkbot_comms)

# Each area lists its own sources (no GLOB): see the included files.
include(${CMAKE_CURRENT_SOURCE_DIR}/mavlink/mavlink.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gnss/gnss.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/link/link.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/vehicle/vehicle.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/station/station.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/tiles/tiles.cmake)
