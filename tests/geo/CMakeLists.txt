parkbot_add_qt_test(NAME test_geo SOURCES test_geo.cpp LIBS parkbot_core parkbot_testsupport ${GeographicLib_LIBRARIES})
target_include_directories(test_geo PRIVATE ${GeographicLib_INCLUDE_DIRS})
