# libFuzzer targets for the parsers (pure C++, no Qt). A separate CMake project,
# configured with clang-14 by scripts/fuzz:  ./scripts/fuzz [SECONDS_PER_TARGET]
# Each target is a CTest test that fuzzes for PARKBOT_FUZZ_SECONDS with ASan + UBSan.
cmake_minimum_required(VERSION 3.25)
project(ParkbotFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PARKBOT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(PARKBOT_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs")
set(PARKBOT_SHARED_DATA "${PARKBOT_ROOT}/../shared/data" CACHE PATH "Shared test data (seed corpora)")

set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

# The core pieces parsers may need (parkbot::Error), built statically here.
include(GenerateExportHeader)
add_library(fuzz_core STATIC ${PARKBOT_ROOT}/core/error.cpp)
generate_export_header(fuzz_core BASE_NAME PARKBOT_CORE
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/parkbot/core_export.hpp)
target_compile_definitions(fuzz_core PUBLIC PARKBOT_CORE_STATIC_DEFINE PRIVATE PARKBOT_VERSION_STRING="fuzz")
target_include_directories(fuzz_core PUBLIC ${PARKBOT_ROOT}/core/include ${CMAKE_CURRENT_BINARY_DIR}/include
                                            ${PARKBOT_ROOT}/comms/include)
target_compile_options(fuzz_core PUBLIC ${FUZZ_FLAGS})

enable_testing()

# parkbot_add_fuzzer(NAME <name> SOURCES <src...> [CORPUS <dir>])
function(parkbot_add_fuzzer)
  cmake_parse_arguments(F "" "NAME;CORPUS" "SOURCES" ${ARGN})
  add_executable(${F_NAME} ${F_SOURCES})
  target_link_libraries(${F_NAME} PRIVATE fuzz_core)
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${F_NAME})
  file(MAKE_DIRECTORY ${corpus})
  set(seed_args "")
  if(F_CORPUS)
    set(seed_args ${F_CORPUS})
  endif()
  add_test(NAME ${F_NAME}
           COMMAND ${F_NAME} -max_total_time=${PARKBOT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 ${corpus} ${seed_args})
  set_tests_properties(${F_NAME} PROPERTIES LABELS fuzz TIMEOUT 3600)
endfunction()

# Each area registers its targets (no GLOB).
include(${CMAKE_CURRENT_SOURCE_DIR}/field.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gnss.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/mavlink.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/onboard.cmake OPTIONAL)
