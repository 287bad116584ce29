# Tests of perception (decision rule, colour classifier) on frames the simulated camera renders.
parkbot_add_qt_test(NAME test_perception SOURCES test_perception.cpp LIBS parkbot_core parkbot_sim opencv_imgcodecs opencv_imgproc TIMEOUT 120)
# The ONNX backend, model cards, the factory and the evaluation metrics, on the committed tiny
# fixture models (tests/perception/data/make_fixture_model.py made them; no Python at run time).
parkbot_add_qt_test(NAME test_onnx_classifier SOURCES test_onnx_classifier.cpp
                    LIBS parkbot_core parkbot_testsupport opencv_imgcodecs opencv_imgproc TIMEOUT 60)
# parkbot classify / evaluate as real processes (DESIGN.md §8).
parkbot_add_qt_test(NAME test_perception_cli SOURCES test_perception_cli.cpp
                    LIBS parkbot_core parkbot_testsupport opencv_imgcodecs Qt6::Network LABEL integration TIMEOUT 60)
add_dependencies(test_perception_cli parkbot parkbot-onboard)
# parkbot dataset build (app/dataset) on a few of the real grass photos, and as a real process.
parkbot_add_qt_test(NAME test_dataset_build SOURCES test_dataset_build.cpp
                    LIBS parkbot_dataset parkbot_testsupport opencv_imgcodecs opencv_imgproc LABEL integration TIMEOUT 120)
add_dependencies(test_dataset_build parkbot)
# A robot's capture folder made into a dataset (parkbot dataset split).
parkbot_add_qt_test(NAME test_capture_split SOURCES test_capture_split.cpp
                    LIBS parkbot_dataset parkbot_testsupport opencv_imgcodecs opencv_imgproc LABEL unit TIMEOUT 60)
# The training tool's figures and its card's JSON (tools/train/metrics.py: the standard library
# only, so no PyTorch is needed to test it).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME test_train_metrics COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_train_metrics.py)
  set_tests_properties(test_train_metrics PROPERTIES LABELS unit TIMEOUT 30)
else()
  message(WARNING "python3 not found: test_train_metrics (tools/train/metrics.py) is not registered")
endif()
# The training tool's loss needs PyTorch, which only `scripts/bootstrap --training` installs (CI
# does not): registered where Debian's python3 can import torch.
if(EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import torch" RESULT_VARIABLE parkbot_torch_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(EXISTS /usr/bin/python3 AND parkbot_torch_missing EQUAL 0)
  add_test(NAME test_train_loss COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_train_loss.py)
  set_tests_properties(test_train_loss PROPERTIES LABELS unit TIMEOUT 60)
else()
  message(STATUS "python3-torch not installed: test_train_loss (tools/train/train.py's loss) is not registered")
endif()
