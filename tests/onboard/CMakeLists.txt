# The real parkbot-onboard --sim process against a station built from the comms classes.
parkbot_add_qt_test(NAME test_onboard_sim SOURCES test_onboard_sim.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport LABEL integration TIMEOUT 300)
add_dependencies(test_onboard_sim parkbot-onboard)
