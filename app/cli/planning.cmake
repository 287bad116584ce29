# The coverage planner's subcommand: parkbot plan.
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_plan.cpp)
