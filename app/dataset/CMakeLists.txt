# parkbot_dataset: builds training datasets of grass patch crops from labelled photos
# (`parkbot dataset build`). An app library: it uses OpenCV's image codecs, which core does not.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(parkbot_dataset STATIC
  dataset_builder.cpp
  capture_index.cpp
  capture_split.cpp
  patch_sampler.cpp
  photo_split.cpp
  synthetic_litter.cpp
  yolo_labels.cpp
)
target_include_directories(parkbot_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(parkbot_dataset SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(parkbot_dataset PUBLIC parkbot_core opencv_core PRIVATE parkbot_sim opencv_imgproc opencv_imgcodecs)
parkbot_set_warnings(parkbot_dataset)
