# Benchmarks of the onboard loop's parts (core/autonomy and its pieces, the simulated camera).
# --trial runs whole in-process trials with the tests' harness (no Qt in it).
add_executable(autonomy_bench ${CMAKE_CURRENT_LIST_DIR}/autonomy_bench.cpp
               ${CMAKE_CURRENT_LIST_DIR}/../tests/autonomy/trial_harness.cpp)
target_include_directories(autonomy_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../tests/autonomy)
target_link_libraries(autonomy_bench PRIVATE parkbot_core parkbot_sim benchmark::benchmark)
target_compile_definitions(autonomy_bench PRIVATE PARKBOT_DEFAULT_SHARED_DATA="${PARKBOT_SHARED_DATA}")
set_target_properties(autonomy_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(autonomy_bench)
