qt_add_executable(parkbot-station main.cpp)
target_compile_definitions(parkbot-station PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot-station PRIVATE parkbot_ui parkbot_comms parkbot_records Qt6::Widgets)
parkbot_set_warnings(parkbot-station)
qt_add_translations(parkbot-station
  TS_FILES
    ${CMAKE_SOURCE_DIR}/translations/parkbot_de.ts
    ${CMAKE_SOURCE_DIR}/translations/parkbot_es.ts
  SOURCES ${CMAKE_SOURCE_DIR}/ui/main_window.cpp ${CMAKE_SOURCE_DIR}/ui/about_dialog.cpp
  RESOURCE_PREFIX /i18n)
qt_add_resources(parkbot-station "station_resources"
  PREFIX "/"
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES ${CMAKE_SOURCE_DIR}/resources/icons/parkbot.svg)
install(TARGETS parkbot-station RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
