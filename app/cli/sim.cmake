# The simulator's subcommands: parkbot sim world-image (the simulated park as a map background).
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_sim.cpp ${CMAKE_CURRENT_LIST_DIR}/cmd_sim_textures.cpp)
target_link_libraries(parkbot PRIVATE parkbot_sim)
