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
)
target_include_directories(parkbot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_sim PUBLIC parkbot_core PRIVATE opencv_imgproc opencv_imgcodecs)
parkbot_set_warnings(parkbot_sim)
