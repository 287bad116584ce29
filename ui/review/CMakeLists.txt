# parkbot_ui_review: reviewing recorded trials (issue 12): the trials table and its filters
# (QtCore models), the replay clock, the replay on the map (robot, trail, detections, field:
# the live map's layers fed from the records store by time), the timeline, and the review
# window that arranges them. Reads and edits trials only through records::TrialStore.
add_library(parkbot_ui_review STATIC
  trials_table_model.cpp
  trials_filter_proxy.cpp
  replay_clock.cpp
  timeline_events.cpp
  replay_controller.cpp
  timeline_widget.cpp
  trials_filter_bar.cpp
  review_window.cpp
  review_window_edits.cpp
  review_series.cpp
  review_figures.cpp
  review_chart_view.cpp
  review_plots_panel.cpp
  detections_review_list.cpp
  review_truth_editor.cpp
  trial_figures_widget.cpp
  review_compare_markers.cpp
  compare_trials_widget.cpp
  review_panels.cpp
  ../include/parkbot/ui/review/trials_table_model.hpp
  ../include/parkbot/ui/review/trials_filter_proxy.hpp
  ../include/parkbot/ui/review/replay_clock.hpp
  ../include/parkbot/ui/review/timeline_events.hpp
  ../include/parkbot/ui/review/replay_controller.hpp
  ../include/parkbot/ui/review/timeline_widget.hpp
  ../include/parkbot/ui/review/trials_filter_bar.hpp
  ../include/parkbot/ui/review/review_window.hpp
  ../include/parkbot/ui/review/review_series.hpp
  ../include/parkbot/ui/review/review_figures.hpp
  ../include/parkbot/ui/review/review_chart_view.hpp
  ../include/parkbot/ui/review/review_plots_panel.hpp
  ../include/parkbot/ui/review/detections_review_list.hpp
  ../include/parkbot/ui/review/review_truth_editor.hpp
  ../include/parkbot/ui/review/trial_figures_widget.hpp
  ../include/parkbot/ui/review/review_compare_markers.hpp
  ../include/parkbot/ui/review/compare_trials_widget.hpp
  ../include/parkbot/ui/review/review_panels.hpp
)
target_include_directories(parkbot_ui_review PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_review PUBLIC parkbot_ui_livemap parkbot_ui_tools parkbot_ui_models parkbot_ui_map parkbot_records parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_review PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_review)
