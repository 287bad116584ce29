cmake_minimum_required(VERSION 3.25)
project(Parkbot VERSION 0.1.0
        DESCRIPTION "Autonomous park litter-picking robot: ground station and onboard autonomy"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# ccache (installed by scripts/bootstrap) makes rebuilds in fresh build folders cheap: CI and
# every preset share one cache. Base-dir relative hashing so clones in other folders hit it too.
find_program(PARKBOT_CCACHE ccache)
if(PARKBOT_CCACHE)
  set(PARKBOT_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
      ${PARKBOT_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${PARKBOT_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PARKBOT_LAUNCHER})
endif()

# Executables and shared libraries side by side, so the binaries in build/bin find
# each other (the CLI starts parkbot-onboard from its own folder).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)

option(PARKBOT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(PARKBOT_BUILD_TESTS "Build the Qt Test executables" ON)
option(PARKBOT_BUILD_BENCHMARKS "Build the benchmark programs (Google Benchmark)" ON)
set(PARKBOT_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the shared real test data (fields/, gnss/, images/)")

include(ParkbotWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Network SerialPort Sql Charts Svg Test LinguistTools)
qt_standard_project_setup()

add_subdirectory(core)
add_subdirectory(comms)
add_subdirectory(app/records)
add_subdirectory(app/dataset)
add_subdirectory(ui)
add_subdirectory(app/cli)
add_subdirectory(app/onboard)
add_subdirectory(app/station)

if(PARKBOT_BUILD_TESTS)
  # The tests read real data; say where it is missing now rather than in every test later.
  if(NOT EXISTS "${PARKBOT_SHARED_DATA}/fields")
    message(FATAL_ERROR "Shared test data not found at ${PARKBOT_SHARED_DATA} (expected fields/, gnss/, "
                        "images/). Pass -DPARKBOT_SHARED_DATA=/path/to/shared/data or -DPARKBOT_BUILD_TESTS=OFF.")
  endif()
  enable_testing()
  include(ParkbotTesting)
  add_subdirectory(tests)
endif()

if(PARKBOT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  else()
    message(STATUS "Google Benchmark not found: benchmark programs are not built")
  endif()
endif()

include(ParkbotPackaging)
