# Tests of the safety checks (geofence, link loss, RTK gate, battery).
parkbot_add_qt_test(NAME test_safety SOURCES test_safety.cpp LIBS parkbot_core parkbot_testsupport TIMEOUT 60)
