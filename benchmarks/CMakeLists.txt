# Benchmark programs (Google Benchmark): they measure and print; figures go to
# docs/benchmarks.md with the command that produced them. Not run by scripts/test.
include(${CMAKE_CURRENT_SOURCE_DIR}/planning.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/comms.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/autonomy.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/localization.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/geofence.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/live_layers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/backgrounds.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/station.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/estop_latency.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/records.cmake OPTIONAL)
