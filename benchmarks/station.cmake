# Station benchmarks (plain programs, print tables; run with QT_QPA_PLATFORM=offscreen):
# map rendering of the 50 ha plan and a 100 000-point trail, and GUI responsiveness while
# the 50 ha lawn plans on the worker thread. The trail is the live map's TrailLayer (ui/livemap).
foreach(_bench station_render_bench station_planning_bench)
  add_executable(${_bench} ${CMAKE_CURRENT_LIST_DIR}/${_bench}.cpp)
  target_include_directories(${_bench} PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(${_bench} PRIVATE parkbot_ui_planning parkbot_ui_livemap parkbot_ui_map Qt6::Widgets)
  set_target_properties(${_bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  parkbot_set_warnings(${_bench})
endforeach()
