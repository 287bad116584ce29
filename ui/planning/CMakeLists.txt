# parkbot_ui_planning: the planning panel, its worker thread, the plan's map layers and the
# start-picking tool. Plans through the core's planner; no sockets, no SQL.
add_library(parkbot_ui_planning STATIC
  plan_scene.cpp
  narrow_places.cpp
  cell_raster_layer.cpp
  plan_layers.cpp
  pick_start_tool.cpp
  plan_worker.cpp
  planning_panel.cpp
  planner_params_form.cpp
  narrow_places.hpp
  ../include/parkbot/ui/planning/plan_scene.hpp
  ../include/parkbot/ui/planning/cell_raster_layer.hpp
  ../include/parkbot/ui/planning/plan_layers.hpp
  ../include/parkbot/ui/planning/pick_start_tool.hpp
  ../include/parkbot/ui/planning/plan_worker.hpp
  ../include/parkbot/ui/planning/planning_panel.hpp
  ../include/parkbot/ui/planning/planner_params_form.hpp
)
target_include_directories(parkbot_ui_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_planning PUBLIC parkbot_ui_map parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_planning PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_planning)
