# The recorded trials: parkbot trials list|show|export|import|delete|note (app/records), and the
# link recorder `parkbot trial` records through.
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_trials.cpp ${CMAKE_CURRENT_LIST_DIR}/cmd_trials_export.cpp)
target_link_libraries(parkbot PRIVATE parkbot_records_mavlink)
