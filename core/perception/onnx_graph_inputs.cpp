#include "onnx_graph_inputs.hpp"

#include <set>
#include <string_view>

namespace parkbot::perception::detail {

namespace {

// Field numbers of onnx.proto (ModelProto.graph, GraphProto.initializer / input, ...).
constexpr std::uint64_t kModelGraph = 7;
constexpr std::uint64_t kGraphInitializer = 5, kGraphInput = 11;
constexpr std::uint64_t kTensorName = 8;
constexpr std::uint64_t kValueInfoName = 1, kValueInfoType = 2;
constexpr std::uint64_t kTypeTensor = 1, kTensorTypeShape = 2, kShapeDim = 1;
constexpr std::uint64_t kDimValue = 1, kDimParam = 2;

/// One field of a protobuf message: its number, and its payload (length-delimited) or value.
struct Field {
    std::uint64_t number = 0;
    int wireType = 0;
    std::uint64_t value = 0;
    std::string_view bytes;
};

/// Walks the fields of one message; stops (ok() false) at anything malformed.
class WireReader {
public:
    explicit WireReader(std::string_view data) : data_(data) {}
    bool next(Field& f)
    {
        if (pos_ >= data_.size() || bad_)
            return false;
        std::uint64_t tag = 0;
        if (!varint(tag))
            return fail();
        f.number = tag >> 3;
        f.wireType = static_cast<int>(tag & 7);
        switch (f.wireType) {
        case 0:
            return varint(f.value) || fail();
        case 1:
            return skip(8) || fail();
        case 5:
            return skip(4) || fail();
        case 2: {
            std::uint64_t n = 0;
            if (!varint(n) || n > data_.size() - pos_)
                return fail();
            f.bytes = data_.substr(pos_, static_cast<std::size_t>(n));
            pos_ += static_cast<std::size_t>(n);
            return true;
        }
        default:
            return fail(); // groups are not used by onnx.proto
        }
    }
    bool ok() const { return !bad_; }

private:
    bool varint(std::uint64_t& out)
    {
        out = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            if (pos_ >= data_.size())
                return false;
            const auto b = static_cast<std::uint8_t>(data_[pos_++]);
            out |= std::uint64_t(b & 0x7f) << shift;
            if (!(b & 0x80))
                return true;
        }
        return false;
    }
    bool skip(std::size_t n)
    {
        if (n > data_.size() - pos_)
            return false;
        pos_ += n;
        return true;
    }
    bool fail()
    {
        bad_ = true;
        return false;
    }
    std::string_view data_;
    std::size_t pos_ = 0;
    bool bad_ = false;
};

std::optional<std::string_view> lengthField(std::string_view message, std::uint64_t number)
{
    WireReader r(message);
    Field f;
    while (r.next(f))
        if (f.number == number && f.wireType == 2)
            return f.bytes;
    return std::nullopt;
}

std::string stringField(std::string_view message, std::uint64_t number)
{
    const auto v = lengthField(message, number);
    return v ? std::string(*v) : std::string();
}

std::vector<std::int64_t> shapeOf(std::string_view valueInfo)
{
    std::vector<std::int64_t> dims;
    const auto type = lengthField(valueInfo, kValueInfoType);
    const auto tensor = type ? lengthField(*type, kTypeTensor) : std::nullopt;
    const auto shape = tensor ? lengthField(*tensor, kTensorTypeShape) : std::nullopt;
    if (!shape)
        return dims;
    WireReader r(*shape);
    Field f;
    while (r.next(f)) {
        if (f.number != kShapeDim || f.wireType != 2)
            continue;
        std::int64_t d = -1;
        WireReader dr(f.bytes);
        Field df;
        while (dr.next(df))
            if (df.number == kDimValue && df.wireType == 0)
                d = static_cast<std::int64_t>(df.value);
            else if (df.number == kDimParam)
                d = -1;
        dims.push_back(d);
    }
    return dims;
}

} // namespace

std::optional<OnnxInput> firstGraphInput(const std::string& onnxBytes)
{
    const auto graph = lengthField(onnxBytes, kModelGraph);
    if (!graph)
        return std::nullopt;
    std::set<std::string> initializers;
    std::vector<std::string_view> inputs;
    WireReader r(*graph);
    Field f;
    while (r.next(f)) {
        if (f.wireType != 2)
            continue;
        if (f.number == kGraphInitializer)
            initializers.insert(stringField(f.bytes, kTensorName));
        else if (f.number == kGraphInput)
            inputs.push_back(f.bytes);
    }
    if (!r.ok())
        return std::nullopt;
    for (const std::string_view input : inputs) {
        OnnxInput out;
        out.name = stringField(input, kValueInfoName);
        if (initializers.count(out.name))
            continue; // older exporters list the weights as inputs too
        out.dims = shapeOf(input);
        return out;
    }
    return std::nullopt;
}

} // namespace parkbot::perception::detail
