#include "parkbot/comms/mavlink/message_info.hpp"

#include "parkbot/comms/mavlink/crc.hpp"

namespace parkbot::comms::mavlink {

const char* fieldTypeName(FieldType type)
{
    switch (type) {
    case FieldType::Char: return "char";
    case FieldType::Int8: return "int8_t";
    case FieldType::UInt8: return "uint8_t";
    case FieldType::Int16: return "int16_t";
    case FieldType::UInt16: return "uint16_t";
    case FieldType::Int32: return "int32_t";
    case FieldType::UInt32: return "uint32_t";
    case FieldType::Int64: return "int64_t";
    case FieldType::UInt64: return "uint64_t";
    case FieldType::Float: return "float";
    case FieldType::Double: return "double";
    }
    return "?";
}

std::size_t fieldTypeSize(FieldType type)
{
    switch (type) {
    case FieldType::Char:
    case FieldType::Int8:
    case FieldType::UInt8: return 1;
    case FieldType::Int16:
    case FieldType::UInt16: return 2;
    case FieldType::Int32:
    case FieldType::UInt32:
    case FieldType::Float: return 4;
    case FieldType::Int64:
    case FieldType::UInt64:
    case FieldType::Double: return 8;
    }
    return 1;
}

std::uint8_t computeCrcExtra(const MessageInfo& info)
{
    // mavgen: "NAME " then "type name " per non-extension field in wire order, plus the
    // array length as one byte for arrays.
    auto add = [](std::uint16_t crc, const std::string& text) {
        return crcCalculate(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), crc);
    };
    std::uint16_t crc = add(kCrcInit, info.name + " ");
    for (const FieldInfo& f : info.fields) {
        if (f.extension)
            continue;
        crc = add(crc, std::string(fieldTypeName(f.type)) + " " + f.name + " ");
        if (f.arrayLength)
            crc = crcAccumulate(static_cast<std::uint8_t>(f.arrayLength), crc);
    }
    return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

} // namespace parkbot::comms::mavlink
