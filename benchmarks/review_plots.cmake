# Review panels (issue 12): opening a 2-hour trial's plots, detections, figures and the
# comparison from a real records database; --show keeps them on screen for screenshots.
add_executable(bench_review_plots ${CMAKE_CURRENT_LIST_DIR}/review_plots_bench.cpp)
target_link_libraries(bench_review_plots PRIVATE parkbot_ui_review parkbot_records Qt6::Widgets Qt6::Charts)
set_target_properties(bench_review_plots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(bench_review_plots)
