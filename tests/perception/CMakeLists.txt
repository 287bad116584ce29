# Tests of perception (decision rule, colour classifier) on frames the simulated camera renders.
parkbot_add_qt_test(NAME test_perception SOURCES test_perception.cpp LIBS parkbot_core parkbot_sim opencv_imgcodecs opencv_imgproc TIMEOUT 120)
