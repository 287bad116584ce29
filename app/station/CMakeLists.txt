# parkbot_station: the station's wiring (station.cpp), shared by the executable and its
# integration tests; parkbot-station: the command line around it.
add_library(parkbot_station STATIC
  station.cpp
  station.hpp
  station_live.cpp
  station_live_field.cpp
  mission_under_way.hpp
  station_live.hpp
  station_review.cpp
  station_review.hpp
)
target_compile_definitions(parkbot_station PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_include_directories(parkbot_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parkbot_station PUBLIC parkbot_ui parkbot_ui_review parkbot_comms parkbot_records parkbot_records_mavlink Qt6::Widgets)
set_target_properties(parkbot_station PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_station)

qt_add_executable(parkbot-station main.cpp)
target_compile_definitions(parkbot-station PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot-station PRIVATE parkbot_station)
parkbot_set_warnings(parkbot-station)
qt_add_resources(parkbot-station "station_resources"
  PREFIX "/"
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES ${CMAKE_SOURCE_DIR}/resources/icons/parkbot.svg)
install(TARGETS parkbot-station RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
