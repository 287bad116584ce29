parkbot_add_qt_test(NAME test_field SOURCES test_field_files.cpp test_field_validation.cpp test_main.cpp
                    LIBS parkbot_core parkbot_testsupport ${GeographicLib_LIBRARIES})
target_include_directories(test_field PRIVATE ${GeographicLib_INCLUDE_DIRS})
