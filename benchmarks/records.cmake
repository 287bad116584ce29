# Records benchmark (plain program, prints): ingest rows/s, opening a 2-hour trial for replay,
# seeks, and how long recording blocks the calling (GUI) thread.
add_executable(records_bench ${CMAKE_CURRENT_LIST_DIR}/records_bench.cpp)
target_link_libraries(records_bench PRIVATE parkbot_records Qt6::Core)
set_target_properties(records_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(records_bench)
