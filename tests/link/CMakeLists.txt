# Tests of the MAVLink link: transports, protocol endpoints, and the lossy-link proofs
# through the seeded UDP relay (tests/tools). Real sockets and threads throughout.
add_library(parkbot_test_relay STATIC ${CMAKE_SOURCE_DIR}/tests/tools/udp_relay.hpp ${CMAKE_SOURCE_DIR}/tests/tools/udp_relay.cpp)
target_include_directories(parkbot_test_relay PUBLIC ${CMAKE_SOURCE_DIR}/tests/tools)
target_link_libraries(parkbot_test_relay PUBLIC Qt6::Core Qt6::Network)
parkbot_set_warnings(parkbot_test_relay)

parkbot_add_qt_test(NAME test_link_transport SOURCES test_link_transport.cpp link_harness.hpp
                    LIBS parkbot_comms parkbot_test_relay parkbot_testsupport LABEL integration TIMEOUT 120)
target_link_libraries(test_link_transport PRIVATE util)
parkbot_add_qt_test(NAME test_link_protocols SOURCES test_link_protocols.cpp link_harness.hpp
                    LIBS parkbot_comms parkbot_test_relay parkbot_testsupport LABEL integration TIMEOUT 120)
parkbot_add_qt_test(NAME test_link_lossy SOURCES test_link_lossy.cpp link_harness.hpp
                    LIBS parkbot_comms parkbot_test_relay parkbot_testsupport LABEL integration TIMEOUT 300)
parkbot_add_qt_test(NAME test_link_session SOURCES test_link_session.cpp link_harness.hpp
                    LIBS parkbot_comms parkbot_test_relay parkbot_testsupport LABEL integration TIMEOUT 60)
parkbot_add_qt_test(NAME test_link_units SOURCES test_link_units.cpp LIBS parkbot_comms parkbot_testsupport LABEL unit TIMEOUT 30)
# MAVLink signing end to end: key helpers, the real parkbot-onboard --sim child and parkbot trial.
parkbot_add_qt_test(NAME test_link_signing_e2e SOURCES test_link_signing_e2e.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL integration TIMEOUT 240)
add_dependencies(test_link_signing_e2e parkbot parkbot-onboard)
# node-mavlink as a third-party ground station (a real node subprocess).
parkbot_add_qt_test(NAME test_link_gcs_node SOURCES test_link_gcs_node.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL integration TIMEOUT 60)
# The same proofs over 22 seeds (about 10 minutes): run by hand or by a soak job, not scripts/test.
parkbot_add_qt_test(NAME test_link_lossy_soak SOURCES test_link_lossy.cpp link_harness.hpp
                    LIBS parkbot_comms parkbot_test_relay parkbot_testsupport LABEL soak TIMEOUT 1200)
target_compile_definitions(test_link_lossy_soak PRIVATE PARKBOT_LINK_SOAK)
# The relay as a program, for impairing a real robot/station pair by hand.
add_executable(parkbot-udp-relay ${CMAKE_SOURCE_DIR}/tests/tools/udp_relay_main.cpp)
target_link_libraries(parkbot-udp-relay PRIVATE parkbot_test_relay)
parkbot_set_warnings(parkbot-udp-relay)
