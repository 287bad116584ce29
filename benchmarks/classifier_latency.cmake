# Latency of the trash classifiers per 300 x 300 frame on one core (colour, ONNX models). Plain program.
add_executable(classifier_latency_bench ${CMAKE_CURRENT_LIST_DIR}/classifier_latency_bench.cpp)
target_link_libraries(classifier_latency_bench PRIVATE parkbot_core parkbot_sim)
target_compile_definitions(classifier_latency_bench PRIVATE PARKBOT_DEFAULT_SHARED_DATA="${PARKBOT_SHARED_DATA}")
set_target_properties(classifier_latency_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
parkbot_set_warnings(classifier_latency_bench)
