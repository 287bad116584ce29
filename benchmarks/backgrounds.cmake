# Map backgrounds: painting a 49-megapixel georeferenced image (a 50 ha orthophoto at 0.1 m)
# and a screen of Web Mercator tiles, offscreen like the station's map.
find_package(benchmark REQUIRED)
add_executable(bench_map_backgrounds ${CMAKE_CURRENT_LIST_DIR}/backgrounds_bench.cpp)
target_link_libraries(bench_map_backgrounds PRIVATE parkbot_ui_map benchmark::benchmark)
parkbot_set_warnings(bench_map_backgrounds)
set_target_properties(bench_map_backgrounds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
