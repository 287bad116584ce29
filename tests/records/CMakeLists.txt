# The records store (issue 12): schema and migration, the writer, recovery, failures,
# durability under SIGKILL, exports checked by independent readers (node-mavlink, @mcap/core).
find_package(SQLite3 REQUIRED)
add_executable(records_child records_child.cpp)
target_link_libraries(records_child PRIVATE parkbot_records Qt6::Core)
set_target_properties(records_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(records_child)

parkbot_add_qt_test(NAME test_records_store SOURCES test_records_store.cpp
                    LIBS parkbot_records parkbot_testsupport SQLite::SQLite3)
target_include_directories(test_records_store PRIVATE ${CMAKE_SOURCE_DIR}/app/records) # migrations.hpp
parkbot_add_qt_test(NAME test_records_durability SOURCES test_records_durability.cpp
                    LIBS parkbot_records parkbot_testsupport SQLite::SQLite3 LABEL integration TIMEOUT 120)
add_dependencies(test_records_durability records_child)
parkbot_add_qt_test(NAME test_records_export SOURCES test_records_export.cpp
                    LIBS parkbot_records parkbot_testsupport LABEL integration TIMEOUT 400)
add_dependencies(test_records_export parkbot parkbot-onboard)
parkbot_add_qt_test(NAME test_link_recorder SOURCES test_link_recorder.cpp
                    LIBS parkbot_records_mavlink parkbot_testsupport LABEL integration)
