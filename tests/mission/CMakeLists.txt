# Tests of the mission state machine.
parkbot_add_qt_test(NAME test_mission SOURCES test_mission.cpp LIBS parkbot_core TIMEOUT 60)
