# The MAVLink parser fuzzer (pure C++ codec sources; no Qt, no OpenSSL needed). Seeds: a tlog
# and a raw stream that node-mavlink wrote (tools/mavlink/interop.js sample), in tests/mavlink/corpus.
parkbot_add_fuzzer(NAME fuzz_mavlink
  SOURCES ${PARKBOT_ROOT}/comms/mavlink/crc.cpp
          ${PARKBOT_ROOT}/comms/mavlink/message_info.cpp
          ${PARKBOT_ROOT}/comms/mavlink/frame.cpp
          ${PARKBOT_ROOT}/comms/mavlink/registry.cpp
          ${PARKBOT_ROOT}/comms/mavlink/parser.cpp
          ${PARKBOT_ROOT}/comms/mavlink/tlog.cpp
          ${CMAKE_CURRENT_LIST_DIR}/fuzz_mavlink.cpp
  CORPUS ${PARKBOT_ROOT}/tests/mavlink/corpus)
