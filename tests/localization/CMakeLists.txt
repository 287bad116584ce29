# Tests of localisation (EKF and the paper's baseline) on simulated runs.
parkbot_add_qt_test(NAME test_localization SOURCES test_localization.cpp localization_scenario.cpp
                    LIBS parkbot_core parkbot_sim TIMEOUT 120)
