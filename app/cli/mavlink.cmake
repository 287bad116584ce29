# The mavlink subcommand (parkbot mavlink decode).
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_mavlink.cpp)
target_link_libraries(parkbot PRIVATE nlohmann_json::nlohmann_json)
