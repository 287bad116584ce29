# One Qt Test executable per area, registered through parkbot_add_qt_test
# (cmake/ParkbotTesting.cmake). Labels: unit (fast, default), integration (processes,
# sockets), soak / fuzz (long: run by scripts/soak and scripts/fuzz, not by scripts/test).
add_library(parkbot_testsupport STATIC support/test_data.cpp support/process_run.cpp support/pty_pair.cpp)
target_link_libraries(parkbot_testsupport PRIVATE util) # openpty
target_include_directories(parkbot_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(parkbot_testsupport PUBLIC Qt6::Core Qt6::Test)
parkbot_set_warnings(parkbot_testsupport)

add_subdirectory(geo)
add_subdirectory(field)
add_subdirectory(planning)
add_subdirectory(localization)
add_subdirectory(guidance)
add_subdirectory(mission)
add_subdirectory(safety)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(autonomy)
add_subdirectory(onboard)
add_subdirectory(gnss)
add_subdirectory(mavlink)
add_subdirectory(link)
add_subdirectory(app)
add_subdirectory(records)
add_subdirectory(ui)
