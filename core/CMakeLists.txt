# parkbot_core: the autonomy core. C++20, no Qt. Shared library with hidden
# visibility: only what core/include/parkbot declares with PARKBOT_CORE_EXPORT is exported.
include(GenerateExportHeader)

add_library(parkbot_core SHARED
  error.cpp
  geo/point.cpp
  geo/local_frame.cpp
  geo/polygon.cpp
  geo/polygon_ops.cpp
  field/field.cpp
  field/problem.cpp
  field/field_builder.cpp
  field/ring_checks.cpp
  field/geojson_io.cpp
  field/kml_io.cpp
  field/gml_reader.cpp
  field/openmower_io.cpp
  field/field_file.cpp
  field/json_support.cpp
)
add_library(Parkbot::core ALIAS parkbot_core)

# Each stage folder lists its own sources (no GLOB): see the included file.
include(${CMAKE_CURRENT_SOURCE_DIR}/planning/planning.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/localization/localization.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/guidance/guidance.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mission/mission.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/safety/safety.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/perception/perception.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/autonomy/autonomy.cmake)

generate_export_header(parkbot_core
  BASE_NAME PARKBOT_CORE
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/parkbot/core_export.hpp)

set_target_properties(parkbot_core PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  OUTPUT_NAME parkbot_core)

target_include_directories(parkbot_core
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${GeographicLib_INCLUDE_DIRS})
target_compile_definitions(parkbot_core PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(parkbot_core
  PUBLIC Eigen3::Eigen
  PRIVATE ${GeographicLib_LIBRARIES} nlohmann_json::nlohmann_json pugixml::pugixml PkgConfig::POLYCLIPPING)
parkbot_set_warnings(parkbot_core)

install(TARGETS parkbot_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)

add_subdirectory(sim)
