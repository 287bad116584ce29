# Review benchmark (plain program, prints): opening a 2-hour trial for replay and seeking in it
# through the review window's ReplayController on a real MapView (store + GUI, not the store alone:
# records_bench measures that). Run with QT_QPA_PLATFORM=offscreen.
add_executable(review_open_bench ${CMAKE_CURRENT_LIST_DIR}/review_open_bench.cpp)
target_link_libraries(review_open_bench PRIVATE parkbot_ui_review parkbot_records Qt6::Widgets)
set_target_properties(review_open_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(review_open_bench)
