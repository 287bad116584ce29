# Sources of perception (core/perception), added to parkbot_core. Frames are cv::Mat in the
# public interface, so OpenCV's core is a public dependency (never highgui: it pulls in Qt 5).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/colour_classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/decision_rule.cpp
)
target_include_directories(parkbot_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(parkbot_core PUBLIC opencv_core PRIVATE opencv_imgproc)
