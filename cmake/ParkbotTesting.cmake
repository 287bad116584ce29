# parkbot_add_qt_test(NAME <name> SOURCES <src...> [LIBS <lib...>] [LABEL <label>] [TIMEOUT <s>])
#
# Builds one Qt Test executable and registers it with CTest. Every test runs with
# QT_QPA_PLATFORM=offscreen and PARKBOT_SHARED_DATA / PARKBOT_BIN_DIR in its
# environment, so it finds the shared real data and the project's executables, and with
# LC_ALL=C.UTF-8, so texts with numbers read the same on every developer's machine (the station
# writes numbers in the interface's locale; tests of another locale set it themselves).
function(parkbot_add_qt_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "parkbot_add_qt_test needs NAME and SOURCES")
  endif()
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE Qt6::Test ${T_LIBS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  parkbot_set_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES
    LABELS "${T_LABEL}"
    TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;PARKBOT_SHARED_DATA=${PARKBOT_SHARED_DATA};PARKBOT_BIN_DIR=${CMAKE_BINARY_DIR}/bin;PARKBOT_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()
