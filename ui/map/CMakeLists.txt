# parkbot_ui_map: the map view, its frame, layers and tile arithmetic. Widgets only: no
# sockets, no SQL (tile sources that need them live in comms and records).
add_library(parkbot_ui_map STATIC
  map_frame.cpp
  tile_math.cpp
  map_layer.cpp
  map_view.cpp
  grid_background_layer.cpp
  layer_list_widget.cpp
  polyline_lod.cpp
  polyline_layer.cpp
  ../include/parkbot/ui/map/map_frame.hpp
  ../include/parkbot/ui/map/tile_math.hpp
  ../include/parkbot/ui/map/map_layer.hpp
  ../include/parkbot/ui/map/map_tool.hpp
  ../include/parkbot/ui/map/map_view.hpp
  ../include/parkbot/ui/map/grid_background_layer.hpp
  ../include/parkbot/ui/map/layer_list_widget.hpp
  ../include/parkbot/ui/map/polyline_lod.hpp
  ../include/parkbot/ui/map/polyline_layer.hpp
  ../include/parkbot/ui/map/visible_rect.hpp
)
target_include_directories(parkbot_ui_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_map PUBLIC parkbot_core Qt6::Widgets)
set_target_properties(parkbot_ui_map PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_map)
include(${CMAKE_CURRENT_SOURCE_DIR}/backgrounds.cmake)
