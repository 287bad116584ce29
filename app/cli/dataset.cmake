# Training datasets and training: parkbot dataset build (app/dataset), parkbot train (runs
# tools/train/train.py; training only, inference never needs Python).
target_sources(parkbot PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cmd_dataset.cpp ${CMAKE_CURRENT_LIST_DIR}/cmd_dataset_capture.cpp
                               ${CMAKE_CURRENT_LIST_DIR}/cmd_train.cpp)
target_link_libraries(parkbot PRIVATE parkbot_dataset)
# Only cmd_train.cpp needs the script's path (a target-wide definition would rebuild every command).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/cmd_train.cpp PROPERTIES
  COMPILE_DEFINITIONS PARKBOT_TRAIN_SCRIPT_SOURCE="${CMAKE_SOURCE_DIR}/tools/train/train.py")
install(FILES ${CMAKE_SOURCE_DIR}/tools/train/train.py ${CMAKE_SOURCE_DIR}/tools/train/models.py
              ${CMAKE_SOURCE_DIR}/tools/train/augment.py ${CMAKE_SOURCE_DIR}/tools/train/metrics.py
              ${CMAKE_SOURCE_DIR}/tools/train/onnx_export.py DESTINATION ${CMAKE_INSTALL_DATADIR}/parkbot/train COMPONENT runtime)
