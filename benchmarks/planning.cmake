# Planner benchmark (Google Benchmark): real fields and generated 10 ha / 50 ha lawns.
find_package(benchmark REQUIRED)
add_executable(bench_planning ${CMAKE_CURRENT_LIST_DIR}/planning_bench.cpp)
target_include_directories(bench_planning PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning)
target_link_libraries(bench_planning PRIVATE parkbot_core benchmark::benchmark)
target_compile_definitions(bench_planning PRIVATE PARKBOT_SHARED_DATA_DIR="${PARKBOT_SHARED_DATA}")
parkbot_set_warnings(bench_planning)
set_target_properties(bench_planning PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
