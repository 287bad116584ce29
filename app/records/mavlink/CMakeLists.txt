# parkbot_records_mavlink: the bridge between a MAVLink link and the records store (frame ->
# rows decoding, the live LinkRecorder, tlog import). parkbot_records itself knows no MAVLink.
add_library(parkbot_records_mavlink STATIC
  frame_row_decoder.cpp
  link_recorder.cpp
  tlog_import.cpp
  include/parkbot/records/mavlink/link_recorder.hpp
)
target_include_directories(parkbot_records_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_records_mavlink PUBLIC parkbot_records parkbot_comms parkbot_core Qt6::Core)
parkbot_set_warnings(parkbot_records_mavlink)
