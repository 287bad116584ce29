# Whole simulated trials in one process (planner, autonomy, simulated rig).
parkbot_add_qt_test(NAME test_autonomy_trial SOURCES test_autonomy_trial.cpp trial_harness.cpp
                    LIBS parkbot_core parkbot_sim parkbot_testsupport LABEL integration TIMEOUT 300)
