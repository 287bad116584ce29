# parkbot-onboard: the robot daemon. Wiring only: options, the simulated mission runner, the
# mapping of commands and telemetry between the autonomy and the MAVLink endpoint.
qt_add_executable(parkbot-onboard
  main.cpp
  onboard_options.cpp
  command_bridge.cpp
  telemetry_publisher.cpp
  sim_mission_runner.cpp
)
target_compile_definitions(parkbot-onboard PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot-onboard PRIVATE parkbot_core parkbot_sim parkbot_comms Qt6::Core)
parkbot_set_warnings(parkbot-onboard)
install(TARGETS parkbot-onboard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
