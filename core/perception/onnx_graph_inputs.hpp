#pragma once
// The declared shape of an ONNX model's first real input, read straight from the protobuf bytes
// (OpenCV 4.6's dnn has no public call for it, and a convolutional network with global pooling
// runs at any size, so a dummy forward alone would not catch a card whose input size is wrong).
// Internal to core/perception.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::perception::detail {

struct OnnxInput {
    std::string name;
    /// One entry per dimension; -1 where the model leaves it open (a dim_param such as "batch").
    std::vector<std::int64_t> dims;
};

/// The first graph input that is not an initializer, or nothing when the bytes are not an ONNX
/// model this reader understands (the caller then relies on the dummy forward alone).
std::optional<OnnxInput> firstGraphInput(const std::string& onnxBytes);

} // namespace parkbot::perception::detail
