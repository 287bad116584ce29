# Localisation benchmark (plain program, prints tables): EKF vs the paper's two-fix method on
# the same simulated drives; --png DIR renders the figures of docs/localization.md.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(localization_bench
  ${CMAKE_CURRENT_LIST_DIR}/localization_bench.cpp
  ${CMAKE_CURRENT_LIST_DIR}/localization_plot.cpp
  ${CMAKE_SOURCE_DIR}/tests/localization/localization_scenario.cpp)
target_include_directories(localization_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/localization ${CMAKE_CURRENT_LIST_DIR})
target_include_directories(localization_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(localization_bench PRIVATE parkbot_core parkbot_sim opencv_core opencv_imgproc opencv_imgcodecs)
set_target_properties(localization_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(localization_bench)
