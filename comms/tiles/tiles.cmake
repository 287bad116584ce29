# comms/tiles: XYZ map tiles over HTTP(S) for the station's map background: the URL template,
# an on-disk cache and a fetcher on its own worker thread. Added to parkbot_comms.
set(_pb_tiles_inc ${CMAKE_CURRENT_LIST_DIR}/../include/parkbot/comms/tiles)
target_sources(parkbot_comms PRIVATE
  ${_pb_tiles_inc}/tile_url_template.hpp
  ${_pb_tiles_inc}/tile_disk_cache.hpp
  ${_pb_tiles_inc}/xyz_tile_fetcher.hpp
  ${CMAKE_CURRENT_LIST_DIR}/xyz_fetch_worker.hpp
  ${CMAKE_CURRENT_LIST_DIR}/tile_url_template.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tile_disk_cache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xyz_fetch_worker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xyz_tile_fetcher.cpp
)
