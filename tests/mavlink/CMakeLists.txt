# Tests of the MAVLink codec (comms/mavlink): unit tests of the codec and tlog, of signing, and
# integration tests against node-mavlink (a real node subprocess, tools/mavlink/interop.js)
# and of the real `parkbot mavlink decode`.
parkbot_add_qt_test(NAME test_mavlink_codec SOURCES test_mavlink_codec.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL unit TIMEOUT 60)
parkbot_add_qt_test(NAME test_mavlink_signing SOURCES test_mavlink_signing.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL unit TIMEOUT 60)
parkbot_add_qt_test(NAME test_mavlink_interop SOURCES test_mavlink_interop.cpp node_peer.cpp
                    LIBS parkbot_comms parkbot_testsupport nlohmann_json::nlohmann_json Qt6::Network
                    LABEL integration TIMEOUT 120)
add_dependencies(test_mavlink_interop parkbot)
