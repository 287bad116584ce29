# Sources of perception (core/perception), added to parkbot_core. Frames are cv::Mat in the
# public interface, so OpenCV's core is a public dependency (never highgui: it pulls in Qt 5).
# dnn runs the learned (ONNX) classifiers, imgcodecs reads the images of an evaluation set,
# OpenSSL's SHA-256 names a model by its bytes.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)
find_package(OpenSSL REQUIRED)
target_sources(parkbot_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/colour_classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/decision_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_card.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_identity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/onnx_graph_inputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/onnx_classifier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_preprocessing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/classifier_factory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_file.cpp
)
target_include_directories(parkbot_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(parkbot_core PUBLIC opencv_core PRIVATE opencv_imgproc opencv_imgcodecs opencv_dnn OpenSSL::Crypto)
# "--model default": the shipped model is found in the source tree too (a build that is not installed).
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/classifier_factory.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS PARKBOT_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/resources/models")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/parkbot/models
        COMPONENT runtime OPTIONAL FILES_MATCHING PATTERN "*.onnx" PATTERN "*.card.json")
