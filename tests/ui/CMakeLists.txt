# The station's widgets, driven with QTest events offscreen. One executable per area.
parkbot_add_qt_test(NAME test_station_map SOURCES test_station_map.cpp
                    LIBS parkbot_ui_map parkbot_testsupport Qt6::Widgets)
parkbot_add_qt_test(NAME test_live_layers SOURCES test_live_layers.cpp LIBS parkbot_ui_livemap parkbot_testsupport Qt6::Charts)
parkbot_add_qt_test(NAME test_live_map_paint SOURCES test_live_map_paint.cpp LIBS parkbot_ui_livemap parkbot_testsupport)
parkbot_add_qt_test(NAME test_camera_panel SOURCES test_camera_panel.cpp LIBS parkbot_ui_livemap Qt6::Charts)
parkbot_add_qt_test(NAME test_messages_panel SOURCES test_messages_panel.cpp LIBS parkbot_ui_livemap)
parkbot_add_qt_test(NAME test_field_models SOURCES test_field_models.cpp LIBS parkbot_ui_models parkbot_testsupport)
find_package(SQLite3 REQUIRED) # test_station_backgrounds writes its MBTiles fixture with the C API
parkbot_add_qt_test(NAME test_station_backgrounds SOURCES test_station_backgrounds.cpp test_station_backgrounds_xyz.cpp background_checks.cpp tile_http_server.cpp mbtiles_fixture.cpp LIBS parkbot_ui_map parkbot_sim parkbot_testsupport Qt6::Widgets SQLite::SQLite3 ${GeographicLib_LIBRARIES} opencv_core)
parkbot_add_qt_test(NAME test_planning_panel SOURCES test_planning_panel.cpp LIBS parkbot_ui_planning parkbot_testsupport Qt6::Widgets LABEL integration TIMEOUT 120)
target_include_directories(test_planning_panel PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning) # random_field.hpp
add_dependencies(test_planning_panel parkbot) # compares with the real `parkbot plan`
# Link security (signing dialog, indicator), the RTK panel against RTKLIB str2str, recording a boundary by driving.
parkbot_add_qt_test(NAME test_signing_ui SOURCES test_signing_ui.cpp LIBS parkbot_ui_security parkbot_testsupport Qt6::Widgets)
parkbot_add_qt_test(NAME test_rtk_panel SOURCES test_rtk_panel.cpp
                    LIBS parkbot_ui_rtk parkbot_testsupport Qt6::Widgets Qt6::Network LABEL integration TIMEOUT 120)
parkbot_add_qt_test(NAME test_boundary_recorder SOURCES test_boundary_recorder.cpp LIBS parkbot_ui_rtk parkbot_testsupport Qt6::Widgets)
parkbot_add_qt_test(NAME test_field_editor SOURCES test_field_editor.cpp LIBS parkbot_ui_tools parkbot_testsupport)
# Supervising the real parkbot-onboard --sim child live: connect, upload, hold-to-confirm, e-stop, manual drive, link loss, the demo.
parkbot_add_qt_test(NAME test_station_live SOURCES test_station_live.cpp LIBS parkbot_ui_live parkbot_testsupport Qt6::Widgets SQLite::SQLite3 LABEL integration TIMEOUT 240)
add_dependencies(test_station_live parkbot-onboard)
# Dataset capture: the capture panel and `parkbot dataset capture` against the real robot process.
parkbot_add_qt_test(NAME test_capture SOURCES test_capture.cpp LIBS parkbot_ui_live parkbot_testsupport Qt6::Widgets
                    LABEL integration TIMEOUT 180)
add_dependencies(test_capture parkbot-onboard parkbot)
# A run from the station against the real robot: rake and brush by hand, the fix badge's satellites and
# correction age, the trial's commands from the upload on, and a station closing mid-run.
parkbot_add_qt_test(NAME test_station_live_run SOURCES test_station_live_run.cpp
                    LIBS parkbot_ui_live parkbot_ui_livemap parkbot_records_mavlink parkbot_testsupport Qt6::Widgets SQLite::SQLite3 LABEL integration TIMEOUT 180)
add_dependencies(test_station_live_run parkbot-onboard parkbot)
parkbot_add_qt_test(NAME test_boundary_drive SOURCES test_boundary_drive.cpp
                    LIBS parkbot_comms parkbot_testsupport LABEL integration TIMEOUT 90)
add_dependencies(test_boundary_drive parkbot-onboard)
# The whole window as parkbot-station wires it (app/station Station): open, plan like the CLI, drop, settings, German.
parkbot_add_qt_test(NAME test_station_window SOURCES test_station_window.cpp
                    LIBS parkbot_station parkbot_testsupport Qt6::Widgets LABEL integration TIMEOUT 300)
add_dependencies(test_station_window parkbot parkbot-station parkbot-onboard)
parkbot_add_qt_test(NAME test_station_screen SOURCES test_station_screen.cpp
                    LIBS parkbot_station parkbot_testsupport Qt6::Widgets LABEL integration TIMEOUT 120)
add_dependencies(test_station_screen parkbot-station)
parkbot_add_qt_test(NAME test_station_upload SOURCES test_station_upload.cpp
                    LIBS parkbot_station parkbot_testsupport Qt6::Widgets LABEL integration TIMEOUT 180)
add_dependencies(test_station_upload parkbot-onboard)
# Reviewing recorded trials (issue 12): the trials model (QAbstractItemModelTester), replay by time on the map, timeline, delete, notes, export.
parkbot_add_qt_test(NAME test_review SOURCES test_review.cpp LIBS parkbot_ui_review parkbot_station parkbot_testsupport Qt6::Widgets TIMEOUT 90)
parkbot_add_qt_test(NAME test_review_panels SOURCES test_review_panels.cpp LIBS parkbot_ui_review parkbot_records parkbot_testsupport Qt6::Widgets Qt6::Charts)
# Every string the station shows has a German and a Spanish translation: lupdate over the sources
# on copies of translations/*.ts finds nothing new or unfinished (the capture panel's strings once
# went out in English only).
find_program(PARKBOT_LUPDATE NAMES lupdate PATHS /usr/lib/qt6/bin NO_DEFAULT_PATH)
if(PARKBOT_LUPDATE)
  add_test(NAME test_translations_complete COMMAND ${CMAKE_SOURCE_DIR}/scripts/update-translations --check)
  set_tests_properties(test_translations_complete PROPERTIES LABELS unit TIMEOUT 60)
else()
  message(WARNING "lupdate (qt6-l10n-tools) not found: test_translations_complete is not registered")
endif()
