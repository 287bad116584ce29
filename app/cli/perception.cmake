# The classifiers' subcommands: parkbot classify and parkbot evaluate (core/perception; OpenCV
# comes with parkbot_core: no find_package here, Qt's finalizer must not see OpenCV targets in
# this directory).
target_sources(parkbot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/classifier_options.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_classify.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_evaluate.cpp)
