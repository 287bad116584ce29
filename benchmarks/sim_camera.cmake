# The simulated camera: render time per frame and what a classifier calls trash on rendered frames,
# per kind of item and on empty lawn, for the photo and the flat look. Plain program.
add_executable(sim_camera_bench ${CMAKE_CURRENT_LIST_DIR}/sim_camera_bench.cpp)
target_link_libraries(sim_camera_bench PRIVATE parkbot_core parkbot_sim)
set_target_properties(sim_camera_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(sim_camera_bench)
