# Tests of the simulated camera's appearance model (grass atlas, item sprites, compositor, atlas tool).
parkbot_add_qt_test(NAME test_sim_camera SOURCES test_sim_camera.cpp
  LIBS parkbot_core parkbot_sim parkbot_testsupport opencv_imgcodecs opencv_imgproc TIMEOUT 120)
