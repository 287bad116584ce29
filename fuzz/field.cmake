# Field readers and checks on arbitrary bytes: every format, then buildFields().
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
set(_core ${PARKBOT_ROOT}/core)
parkbot_add_fuzzer(NAME fuzz_field
  SOURCES fuzz_field.cpp
    ${_core}/geo/point.cpp ${_core}/geo/local_frame.cpp ${_core}/geo/polygon.cpp ${_core}/geo/polygon_ops.cpp
    ${_core}/field/field.cpp ${_core}/field/problem.cpp ${_core}/field/field_builder.cpp
    ${_core}/field/ring_checks.cpp ${_core}/field/geojson_io.cpp ${_core}/field/kml_io.cpp
    ${_core}/field/gml_reader.cpp ${_core}/field/openmower_io.cpp ${_core}/field/field_file.cpp ${_core}/field/json_support.cpp
  CORPUS ${PARKBOT_SHARED_DATA}/fields)
target_include_directories(fuzz_field PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(fuzz_field PRIVATE ${GeographicLib_LIBRARIES} nlohmann_json::nlohmann_json pugixml::pugixml
                      PkgConfig::POLYCLIPPING)
