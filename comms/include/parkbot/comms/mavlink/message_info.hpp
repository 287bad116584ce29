#pragma once
// Message layout descriptions, derived from each message struct's visit() (one source of
// truth: the struct lists its fields in wire order, i.e. the order common.xml's generator
// produces: non-extension fields sorted by element size, largest first, then extensions in
// XML order). From it come the payload packer/unpacker and the CRC_EXTRA check. Pure C++.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace parkbot::comms::mavlink {

static_assert(std::endian::native == std::endian::little, "the payload packer assumes a little-endian host");

enum class FieldType : std::uint8_t { Char, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float, Double };
enum class FieldFlag : std::uint8_t { None, MavlinkVersion };

/// The C type name as common.xml spells it ("uint8_t", "float", ...).
const char* fieldTypeName(FieldType type);
std::size_t fieldTypeSize(FieldType type);

template <class T> constexpr FieldType fieldTypeOf()
{
    if constexpr (std::is_same_v<T, char>) return FieldType::Char;
    else if constexpr (std::is_same_v<T, std::int8_t>) return FieldType::Int8;
    else if constexpr (std::is_same_v<T, std::uint8_t>) return FieldType::UInt8;
    else if constexpr (std::is_same_v<T, std::int16_t>) return FieldType::Int16;
    else if constexpr (std::is_same_v<T, std::uint16_t>) return FieldType::UInt16;
    else if constexpr (std::is_same_v<T, std::int32_t>) return FieldType::Int32;
    else if constexpr (std::is_same_v<T, std::uint32_t>) return FieldType::UInt32;
    else if constexpr (std::is_same_v<T, std::int64_t>) return FieldType::Int64;
    else if constexpr (std::is_same_v<T, std::uint64_t>) return FieldType::UInt64;
    else if constexpr (std::is_same_v<T, float>) return FieldType::Float;
    else {
        static_assert(std::is_same_v<T, double>, "unsupported MAVLink field type");
        return FieldType::Double;
    }
}

struct FieldInfo {
    std::string name;           ///< as in the XML (snake_case)
    FieldType type = FieldType::UInt8;
    std::size_t arrayLength = 0; ///< 0: scalar
    std::size_t offset = 0;     ///< byte offset in the untruncated payload
    bool extension = false;
    bool mavlinkVersion = false; ///< HEARTBEAT.mavlink_version (uint8_t_mavlink_version)
    std::size_t size() const { return fieldTypeSize(type) * (arrayLength ? arrayLength : 1); }
};

struct MessageInfo {
    std::uint32_t id = 0;
    std::string name;
    std::uint8_t crcExtra = 0;     ///< the constant the struct declares
    std::size_t baseLength = 0;    ///< payload bytes without extensions (MAVLink 1 length)
    std::size_t maxLength = 0;     ///< payload bytes with extensions
    std::vector<FieldInfo> fields; ///< wire order
};

/// CRC_EXTRA as the MAVLink generator computes it from name and non-extension fields.
std::uint8_t computeCrcExtra(const MessageInfo& info);

namespace detail {

struct DescribeVisitor {
    MessageInfo* info;
    bool inExtensions = false;
    void extensions() { inExtensions = true; }
    template <class T> void add(const char* name, std::size_t n, FieldFlag flag)
    {
        FieldInfo f;
        f.name = name;
        f.type = fieldTypeOf<T>();
        f.arrayLength = n;
        f.offset = info->maxLength;
        f.extension = inExtensions;
        f.mavlinkVersion = flag == FieldFlag::MavlinkVersion;
        info->maxLength += f.size();
        if (!inExtensions)
            info->baseLength = info->maxLength;
        info->fields.push_back(std::move(f));
    }
    template <class T> void operator()(const char* name, T&, FieldFlag flag = FieldFlag::None) { add<T>(name, 0, flag); }
    template <class T, std::size_t N> void operator()(const char* name, std::array<T, N>&, FieldFlag flag = FieldFlag::None)
    {
        add<T>(name, N, flag);
    }
};

struct PackVisitor {
    std::uint8_t* out;
    std::size_t offset = 0;
    void extensions() {}
    template <class T> void operator()(const char*, const T& value, FieldFlag = FieldFlag::None)
    {
        std::memcpy(out + offset, &value, sizeof(T));
        offset += sizeof(T);
    }
    template <class T, std::size_t N> void operator()(const char*, const std::array<T, N>& value, FieldFlag = FieldFlag::None)
    {
        std::memcpy(out + offset, value.data(), sizeof(T) * N);
        offset += sizeof(T) * N;
    }
};

struct UnpackVisitor {
    const std::uint8_t* in; ///< zero-padded to the message's maxLength
    std::size_t offset = 0;
    void extensions() {}
    template <class T> void operator()(const char*, T& value, FieldFlag = FieldFlag::None)
    {
        std::memcpy(&value, in + offset, sizeof(T));
        offset += sizeof(T);
    }
    template <class T, std::size_t N> void operator()(const char*, std::array<T, N>& value, FieldFlag = FieldFlag::None)
    {
        std::memcpy(value.data(), in + offset, sizeof(T) * N);
        offset += sizeof(T) * N;
    }
};

} // namespace detail

/// The layout of message struct M (computed once).
template <class M> const MessageInfo& messageInfo()
{
    static const MessageInfo info = [] {
        MessageInfo i;
        i.id = M::kId;
        i.name = M::kName;
        i.crcExtra = M::kCrcExtra;
        M m{};
        detail::DescribeVisitor v{&i};
        m.visit(v);
        return i;
    }();
    return info;
}

/// The untruncated payload of m (maxLength bytes, extensions included).
template <class M> std::vector<std::uint8_t> packPayload(const M& m)
{
    std::vector<std::uint8_t> out(messageInfo<M>().maxLength, 0);
    detail::PackVisitor v{out.data()};
    const_cast<M&>(m).visit(v); // visit() is shared by readers and writers; PackVisitor only reads
    return out;
}

/// Decodes a payload as received: shorter ones (truncated trailing zeros, or MAVLink 1
/// without extensions) are zero-extended; longer ones (a newer definition) are cut.
template <class M> M unpackPayload(const std::uint8_t* data, std::size_t n)
{
    const std::size_t max = messageInfo<M>().maxLength;
    std::array<std::uint8_t, 256> buffer{};
    std::memcpy(buffer.data(), data, n < max ? n : max);
    M m{};
    detail::UnpackVisitor v{buffer.data()};
    m.visit(v);
    return m;
}

/// A fixed char[N] field as a string (up to the first NUL, as MAVLink strings need no terminator).
template <std::size_t N> std::string toString(const std::array<char, N>& text)
{
    std::size_t n = 0;
    while (n < N && text[n] != '\0')
        ++n;
    return std::string(text.data(), n);
}
/// Fills a char[N] field; longer text is cut at N bytes.
template <std::size_t N> void setString(std::array<char, N>& field, const std::string& text)
{
    field.fill('\0');
    std::memcpy(field.data(), text.data(), text.size() < N ? text.size() : N);
}

} // namespace parkbot::comms::mavlink
