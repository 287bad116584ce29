# The simulated camera: render time per frame and what a classifier calls trash on rendered frames,
# per kind of item and on empty lawn, for the photo and the flat look. Plain program.
add_executable(sim_camera_bench ${CMAKE_CURRENT_LIST_DIR}/sim_camera_bench.cpp)
target_link_libraries(sim_camera_bench PRIVATE parkbot_core parkbot_sim)
set_target_properties(sim_camera_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(sim_camera_bench)
# An item passed at a lateral offset: does the paper's rule fire (the off-centre misses of trials).
add_executable(sim_pass_bench ${CMAKE_CURRENT_LIST_DIR}/sim_pass_bench.cpp)
target_link_libraries(sim_pass_bench PRIVATE parkbot_core parkbot_sim)
set_target_properties(sim_pass_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(sim_pass_bench)
