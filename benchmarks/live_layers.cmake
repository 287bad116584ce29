# Live map layers (trail level of detail, coverage tiles): append, sweep and paint costs at
# 100 000 fixes and 4 million cells, rendered offscreen like the station's map.
find_package(benchmark REQUIRED)
add_executable(bench_live_layers ${CMAKE_CURRENT_LIST_DIR}/live_layers_bench.cpp)
target_link_libraries(bench_live_layers PRIVATE parkbot_ui_livemap benchmark::benchmark)
parkbot_set_warnings(bench_live_layers)
set_target_properties(bench_live_layers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
