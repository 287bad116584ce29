#pragma once
// UTC wall-clock times as the records database stores them: ISO 8601 text with a Z
// (2026-12-13T09:00:00.250Z) for humans and exports, int64 microseconds since the UNIX
// epoch (t_us) for the streams, because tlog timestamps and seeks are in microseconds.

#include <cstdint>
#include <string>

namespace parkbot::records {

/// Now, in microseconds since 1970-01-01T00:00:00Z.
std::int64_t nowUtcMicros();
/// ISO 8601 with milliseconds and Z, e.g. 2026-12-13T09:00:00.250Z.
std::string isoUtcFromMicros(std::int64_t t_us);
/// Parses ISO 8601 UTC (YYYY-MM-DDTHH:MM:SS[.fff][Z]); throws parkbot::Error naming the text.
std::int64_t microsFromIsoUtc(const std::string& iso);
/// isoUtcFromMicros(nowUtcMicros()).
std::string nowIsoUtc();

} // namespace parkbot::records
