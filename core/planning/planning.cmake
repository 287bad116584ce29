# Sources of the coverage planner (core/planning), added to parkbot_core.
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/coverage_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stc_forest.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stc_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stc_tour.cpp
  ${CMAKE_CURRENT_LIST_DIR}/diagonal_moves.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/boustrophedon_walk.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coverage_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_checker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plan_render.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plan_export.cpp
  ${CMAKE_CURRENT_LIST_DIR}/qgc_plan.cpp
)
# Plan pictures (plan_render.cpp): OpenCV without any GUI module.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_include_directories(parkbot_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(parkbot_core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
