# The GUI thread's longest block while the demo's run streams, in the whole station window
# (app/station Station) against the real parkbot-onboard --sim process.
add_executable(station_gui_gap_bench ${CMAKE_CURRENT_LIST_DIR}/station_gui_gap_bench.cpp)
target_link_libraries(station_gui_gap_bench PRIVATE parkbot_station Qt6::Widgets)
set_target_properties(station_gui_gap_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(station_gui_gap_bench parkbot-onboard)
parkbot_set_warnings(station_gui_gap_bench)

# The GUI thread while the station re-plans the robot's copy of the 50 ha lawn after each edit.
add_executable(station_edit_gap_bench ${CMAKE_CURRENT_LIST_DIR}/station_edit_gap_bench.cpp)
target_include_directories(station_edit_gap_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(station_edit_gap_bench PRIVATE parkbot_station Qt6::Widgets Qt6::Test)
set_target_properties(station_edit_gap_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(station_edit_gap_bench)
