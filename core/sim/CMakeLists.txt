# parkbot_sim: the simulated world and sensors. Static, and never linked into a
# real robot build (only parkbot-onboard --sim and tests use it).
add_library(parkbot_sim STATIC
  sim_clock.cpp
  skid_steer_robot.cpp
  inertial_models.cpp
  gnss_receiver_sim.cpp
  sim_world.cpp
  camera_renderer.cpp
  rake_model.cpp
  sim_rig.cpp
  trial_metrics.cpp
  world_image.cpp
  grass_atlas.cpp
  grass_ground.cpp
  atlas_builder.cpp
  item_sprites.cpp
  patch_compositor.cpp
  litter_cutouts.cpp
)
target_include_directories(parkbot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_sim PUBLIC parkbot_core PRIVATE opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
# The grass atlas (resources/sim, made by `parkbot sim textures`): found in the source tree by a
# build, under share/parkbot/sim by an installed one, or where PARKBOT_SIM_ASSETS says.
target_compile_definitions(parkbot_sim PRIVATE PARKBOT_SIM_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/resources/sim")
install(FILES ${PROJECT_SOURCE_DIR}/resources/sim/grass-atlas.jpg ${PROJECT_SOURCE_DIR}/resources/sim/grass-atlas.json
              ${PROJECT_SOURCE_DIR}/resources/sim/litter-cutouts.png ${PROJECT_SOURCE_DIR}/resources/sim/litter-cutouts.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/parkbot/sim COMPONENT runtime)
parkbot_set_warnings(parkbot_sim)
