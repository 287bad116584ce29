# Tests of guidance (path follower) in closed loop with the simulated robot.
parkbot_add_qt_test(NAME test_guidance SOURCES test_guidance.cpp LIBS parkbot_core parkbot_sim TIMEOUT 120)
