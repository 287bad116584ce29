# The map's backgrounds beyond the grid: Web Mercator tile layers (MBTiles through
# parkbot_records, XYZ servers through parkbot_comms: the SQL and the sockets stay there),
# georeferenced images with world files (UTM via GeographicLib), and the factory that makes
# one from a --background text. Added to parkbot_ui_map.
set(_pb_bg_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/ui/map)
target_sources(parkbot_ui_map PRIVATE
  ${_pb_bg_inc}/tile_source.hpp
  ${_pb_bg_inc}/tile_layer.hpp
  ${_pb_bg_inc}/mbtiles_tile_source.hpp
  ${_pb_bg_inc}/xyz_tile_source.hpp
  ${_pb_bg_inc}/world_file.hpp
  ${_pb_bg_inc}/geo_image_layer.hpp
  ${_pb_bg_inc}/background_factory.hpp
  ${_pb_bg_inc}/image_offset_widget.hpp
  ${CMAKE_CURRENT_LIST_DIR}/mbtiles_worker.hpp
  ${CMAKE_CURRENT_LIST_DIR}/tile_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tile_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mbtiles_tile_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xyz_tile_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/world_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/geo_image_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/background_factory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_offset_widget.cpp
)
target_include_directories(parkbot_ui_map PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(parkbot_ui_map PUBLIC parkbot_comms parkbot_records PRIVATE ${GeographicLib_LIBRARIES})
