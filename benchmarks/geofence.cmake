# Geofence benchmark (plain program, prints a table): 1000 seeded noisy runs of the real
# Autonomy on the simulated rig, each driving a leg across the fence; counts breaches.
add_executable(geofence_bench ${CMAKE_CURRENT_LIST_DIR}/geofence_bench.cpp)
target_include_directories(geofence_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning)
target_link_libraries(geofence_bench PRIVATE parkbot_core parkbot_sim)
target_compile_definitions(geofence_bench PRIVATE PARKBOT_SHARED_DATA_DIR="${PARKBOT_SHARED_DATA}")
set_target_properties(geofence_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(geofence_bench)
