# E-stop latency (click to zero wheel command in the simulation truth) and the GUI thread's
# largest gap while a run streams, against the real parkbot-onboard --sim process. Plain program.
add_executable(estop_latency_bench ${CMAKE_CURRENT_LIST_DIR}/estop_latency_bench.cpp
               ${CMAKE_SOURCE_DIR}/tests/tools/udp_relay.hpp ${CMAKE_SOURCE_DIR}/tests/tools/udp_relay.cpp)
target_include_directories(estop_latency_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/tools)
target_link_libraries(estop_latency_bench PRIVATE parkbot_ui_live parkbot_comms parkbot_core Qt6::Widgets Qt6::Network)
target_compile_definitions(estop_latency_bench PRIVATE PARKBOT_SHARED_DATA_DIR="${PARKBOT_SHARED_DATA}")
set_target_properties(estop_latency_bench PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(estop_latency_bench parkbot-onboard)
parkbot_set_warnings(estop_latency_bench)
