parkbot_add_qt_test(NAME test_cli_field SOURCES test_cli_field.cpp LIBS parkbot_testsupport LABEL integration)
add_dependencies(test_cli_field parkbot parkbot-onboard)
find_package(SQLite3 REQUIRED)
parkbot_add_qt_test(NAME test_records SOURCES test_records.cpp LIBS parkbot_records parkbot_testsupport SQLite::SQLite3)
parkbot_add_qt_test(NAME test_station_ui SOURCES test_station_ui.cpp LIBS parkbot_ui parkbot_testsupport Qt6::Widgets)
parkbot_add_qt_test(NAME test_link_url SOURCES test_link_url.cpp LIBS parkbot_comms parkbot_testsupport)
target_compile_definitions(test_station_ui PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
# parkbot trial: the command, the real parkbot-onboard child, the records file.
parkbot_add_qt_test(NAME test_cli_trial SOURCES test_cli_trial.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport SQLite::SQLite3 LABEL integration TIMEOUT 400)
add_dependencies(test_cli_trial parkbot parkbot-onboard)
# Same seed, same trial: `parkbot trial` at two speed-ups, the robot after different waits.
parkbot_add_qt_test(NAME test_trial_determinism SOURCES test_trial_determinism.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport LABEL integration TIMEOUT 300)
add_dependencies(test_trial_determinism parkbot parkbot-onboard)
parkbot_add_qt_test(NAME test_trial_supervisor SOURCES test_trial_supervisor.cpp
                    LIBS parkbot_comms parkbot_core parkbot_testsupport LABEL integration TIMEOUT 120)
