// Field files are operator input: any bytes must give fields or problems or a
// parkbot::Error, never a crash, hang or sanitizer report.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    // The first byte picks the reader, so one corpus exercises all of them.
    const std::string content(reinterpret_cast<const char*>(data) + 1, size - 1);
    const auto format = static_cast<parkbot::FieldFormat>(data[0] % 4);
    try {
        parkbot::FieldBuildOptions options;
        if (data[0] & 0x80)
            options.localOrigin = parkbot::GeoPoint{47.0, 8.0, 0.0};
        const auto result = parkbot::buildFields(parkbot::readFieldDocument(format, content), options);
        if (result.ok() && format != parkbot::FieldFormat::Gml)
            (void)parkbot::writeFieldDocument(format, result.fields);
    } catch (const parkbot::Error&) {
    }
    return 0;
}
