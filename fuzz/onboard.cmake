# libFuzzer target of the actuator bridge's line protocol (app/onboard/bridge_protocol.cpp, pure C++).
# Seeds: lines of every message type (fuzz/bridge-seeds).
parkbot_add_fuzzer(NAME fuzz_bridge
  SOURCES ${PARKBOT_ROOT}/app/onboard/bridge_protocol.cpp ${CMAKE_CURRENT_LIST_DIR}/fuzz_bridge.cpp
  CORPUS ${CMAKE_CURRENT_LIST_DIR}/bridge-seeds)
target_include_directories(fuzz_bridge PRIVATE ${PARKBOT_ROOT}/app/onboard)
