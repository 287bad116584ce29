# libFuzzer targets of the GNSS parsers (comms/gnss, pure C++). Seeds: the real receiver logs.
set(PARKBOT_GNSS_PARSERS
  ${PARKBOT_ROOT}/comms/gnss/fix_class.cpp
  ${PARKBOT_ROOT}/comms/gnss/nmea.cpp
  ${PARKBOT_ROOT}/comms/gnss/ubx.cpp
  ${PARKBOT_ROOT}/comms/gnss/rtcm3.cpp
  ${PARKBOT_ROOT}/comms/gnss/rtcm2.cpp
  ${PARKBOT_ROOT}/comms/gnss/stream_splitter.cpp
  ${PARKBOT_ROOT}/comms/gnss/epoch_assembler.cpp
  ${PARKBOT_ROOT}/comms/gnss/rtcm_diagnostics.cpp
  ${PARKBOT_ROOT}/comms/gnss/rtcm_fragments.cpp
  ${PARKBOT_ROOT}/comms/gnss/ntrip_protocol.cpp
)
parkbot_add_fuzzer(NAME fuzz_nmea SOURCES ${PARKBOT_GNSS_PARSERS} ${CMAKE_CURRENT_LIST_DIR}/fuzz_nmea.cpp
                   CORPUS ${PARKBOT_SHARED_DATA}/gnss)
parkbot_add_fuzzer(NAME fuzz_ubx SOURCES ${PARKBOT_GNSS_PARSERS} ${CMAKE_CURRENT_LIST_DIR}/fuzz_ubx.cpp
                   CORPUS ${PARKBOT_SHARED_DATA}/gnss)
parkbot_add_fuzzer(NAME fuzz_rtcm3 SOURCES ${PARKBOT_GNSS_PARSERS} ${CMAKE_CURRENT_LIST_DIR}/fuzz_rtcm3.cpp
                   CORPUS ${PARKBOT_SHARED_DATA}/gnss)
