# parkbot: the station logic without widgets. Each subcommand lives in its own
# cmd_*.cpp and registers itself (command_registry.hpp); main.cpp lists every
# subcommand, present and planned, for --help.
qt_add_executable(parkbot
  main.cpp
  command_registry.cpp
  cli_support.cpp
  cmd_field.cpp
)
target_compile_definitions(parkbot PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot PRIVATE parkbot_core parkbot_comms parkbot_records Qt6::Core)
parkbot_set_warnings(parkbot)
set_target_properties(parkbot PROPERTIES MACOSX_BUNDLE OFF)

# Areas add their subcommands' sources here (no GLOB): see the included files.
include(${CMAKE_CURRENT_SOURCE_DIR}/planning.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/gnss.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/mavlink.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/trial.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/trials.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/perception.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/dataset.cmake OPTIONAL)

install(TARGETS parkbot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
