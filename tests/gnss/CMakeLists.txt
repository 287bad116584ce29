# Tests of gnss (see tests/CMakeLists.txt).
add_library(gnss_test_util STATIC gnss_test_util.cpp)
target_link_libraries(gnss_test_util PUBLIC Qt6::Core parkbot_testsupport)
target_include_directories(gnss_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
parkbot_set_warnings(gnss_test_util)

# Pure parsers and protocol functions.
parkbot_add_qt_test(NAME test_gnss_parsers SOURCES test_gnss_parsers.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL unit TIMEOUT 30)
parkbot_add_qt_test(NAME test_gnss_protocols SOURCES test_gnss_protocols.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util LABEL unit TIMEOUT 30)
# Against gpsd's regression logs and gpsdecode (runs `parkbot gnss decode` / `rtcm stats`).
parkbot_add_qt_test(NAME test_gnss_gpsd SOURCES test_gnss_gpsd.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util LABEL integration TIMEOUT 60)
# GPS_RTCM_DATA relay through the MAVLink codec and node-mavlink (tools/gnss/rtcm_relay.js).
parkbot_add_qt_test(NAME test_gnss_relay SOURCES test_gnss_relay.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util LABEL integration TIMEOUT 60)
# Against a real caster (RTKLIB str2str) on loopback; about 20 s.
parkbot_add_qt_test(NAME test_gnss_ntrip SOURCES test_gnss_ntrip.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util Qt6::Network LABEL integration TIMEOUT 120)
# The receiver driver on a pseudo-terminal (a real serial device for QSerialPort).
parkbot_add_qt_test(NAME test_gnss_receiver SOURCES test_gnss_receiver.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util Qt6::SerialPort util LABEL integration TIMEOUT 60)
# The RTK panel's logic: the debounced corrections alarm (fake clock), CRC errors by type.
parkbot_add_qt_test(NAME test_rtk_units SOURCES test_rtk_units.cpp
                    LIBS parkbot_comms parkbot_testsupport gnss_test_util LABEL unit TIMEOUT 30)
