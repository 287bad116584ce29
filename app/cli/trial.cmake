# The whole-trial subcommand: parkbot trial (station logic in comms/station, records in app/records).
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_trial.cpp ${CMAKE_CURRENT_LIST_DIR}/trial_model.cpp)
