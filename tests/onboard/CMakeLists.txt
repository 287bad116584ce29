# The real parkbot-onboard --sim process against a station built from the comms classes.
parkbot_add_qt_test(NAME test_onboard_sim SOURCES test_onboard_sim.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport LABEL integration TIMEOUT 300)
add_dependencies(test_onboard_sim parkbot-onboard)

# The real robot's drivers (app/onboard): the actuator bridge's line protocol, its serial class
# against a pty that plays the microcontroller, and the GNSS fix conversion on a real log.
set(PARKBOT_ONBOARD_DIR ${PROJECT_SOURCE_DIR}/app/onboard)
parkbot_add_qt_test(NAME test_onboard_drivers
                    SOURCES test_onboard_drivers.cpp ${PARKBOT_ONBOARD_DIR}/bridge_protocol.cpp
                            ${PARKBOT_ONBOARD_DIR}/actuator_bridge.hpp ${PARKBOT_ONBOARD_DIR}/actuator_bridge.cpp
                            ${PARKBOT_ONBOARD_DIR}/gnss_fix_conversion.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport Qt6::SerialPort util LABEL unit TIMEOUT 60)
target_include_directories(test_onboard_drivers PRIVATE ${PARKBOT_ONBOARD_DIR})

# The real parkbot-onboard process without --sim: GNSS and actuator bridge on ptys played by
# the test (a real receiver log; the bridge protocol), a camera video made from real photos.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
parkbot_add_qt_test(NAME test_onboard_hardware
                    SOURCES test_onboard_hardware.cpp ${PARKBOT_ONBOARD_DIR}/bridge_protocol.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport opencv_core opencv_imgproc opencv_imgcodecs
                         opencv_videoio util
                    LABEL integration TIMEOUT 240)
target_include_directories(test_onboard_hardware PRIVATE ${PARKBOT_ONBOARD_DIR})
target_include_directories(test_onboard_hardware SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(test_onboard_hardware parkbot-onboard)

# The robot's planning from the station's fence and parameters (app/onboard/onboard_planning).
parkbot_add_qt_test(NAME test_onboard_planning
                    SOURCES test_onboard_planning.cpp ${PROJECT_SOURCE_DIR}/app/onboard/onboard_planning.cpp
                            ${PROJECT_SOURCE_DIR}/app/onboard/onboard_planning.hpp
                    LIBS parkbot_comms parkbot_core parkbot_test_relay parkbot_testsupport LABEL integration TIMEOUT 120)
target_include_directories(test_onboard_planning PRIVATE ${PROJECT_SOURCE_DIR}/app/onboard ${PROJECT_SOURCE_DIR}/tests/link)

# The robot's dataset capture writer (app/onboard/frame_capture) on real files.
parkbot_add_qt_test(NAME test_frame_capture
                    SOURCES test_frame_capture.cpp ${PARKBOT_ONBOARD_DIR}/frame_capture.cpp ${PARKBOT_ONBOARD_DIR}/frame_capture.hpp
                    LIBS parkbot_core parkbot_dataset opencv_core opencv_imgproc opencv_imgcodecs LABEL unit TIMEOUT 60)
target_include_directories(test_frame_capture PRIVATE ${PARKBOT_ONBOARD_DIR})
target_include_directories(test_frame_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The robot's dataset capture parameters and its standing-still rule (app/onboard/capture_service).
parkbot_add_qt_test(NAME test_capture_service
                    SOURCES test_capture_service.cpp ${PARKBOT_ONBOARD_DIR}/capture_service.cpp ${PARKBOT_ONBOARD_DIR}/capture_service.hpp
                            ${PARKBOT_ONBOARD_DIR}/frame_capture.cpp ${PARKBOT_ONBOARD_DIR}/frame_capture.hpp
                    LIBS parkbot_comms parkbot_core parkbot_dataset parkbot_test_relay parkbot_testsupport
                         opencv_core opencv_imgproc opencv_imgcodecs LABEL integration TIMEOUT 60)
target_include_directories(test_capture_service PRIVATE ${PARKBOT_ONBOARD_DIR} ${PROJECT_SOURCE_DIR}/tests/link)
target_include_directories(test_capture_service SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
