# Sources of the autonomy wiring (core/autonomy), added to parkbot_core.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/autonomy.cpp
)
target_link_libraries(parkbot_core PRIVATE opencv_imgproc opencv_imgcodecs)
