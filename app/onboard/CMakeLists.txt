# parkbot-onboard: the robot daemon. Wiring only: options, the simulated mission runner, the
# mapping of commands and telemetry between the autonomy and the MAVLink endpoint, and the real
# drivers (actuator bridge, camera, GNSS) with their runner (docs/hardware.md).
qt_add_executable(parkbot-onboard
  main.cpp
  onboard_options.cpp
  onboard_classifier.cpp
  command_bridge.cpp
  manual_pickup.cpp
  telemetry_publisher.cpp
  sim_mission_runner.cpp
  bridge_protocol.cpp
  actuator_bridge.cpp
  camera_source.cpp
  gnss_fix_conversion.cpp
  hardware_mission_runner.cpp
  onboard_planning.cpp
  frame_capture.cpp
  capture_service.cpp
)
# The camera: OpenCV's videoio only (never highgui, which pulls in a GUI toolkit).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
target_include_directories(parkbot-onboard SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(parkbot-onboard PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot-onboard PRIVATE parkbot_core parkbot_sim parkbot_comms parkbot_dataset Qt6::Core Qt6::SerialPort
                                              opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
parkbot_set_warnings(parkbot-onboard)
install(TARGETS parkbot-onboard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
