# Tests of planning (see tests/CMakeLists.txt).
parkbot_add_qt_test(NAME test_planning SOURCES test_planner.cpp test_planner_fields.cpp test_main.cpp
                    LIBS parkbot_core parkbot_testsupport TIMEOUT 120)
# The real `parkbot plan` executable as a subprocess.
if(EXISTS ${CMAKE_SOURCE_DIR}/app/cli/cmd_plan.cpp)
  parkbot_add_qt_test(NAME test_cli_plan SOURCES test_cli_plan.cpp LIBS parkbot_testsupport LABEL integration
                      TIMEOUT 120)
  add_dependencies(test_cli_plan parkbot)
endif()
