#pragma once
// JSON form of RTCM counts and diagnostics, shared by `parkbot rtcm stats`, `parkbot ntrip`
// and the station (Qt part of comms/gnss).

#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"

#include <QJsonObject>

namespace parkbot::gnss {

/// {"messages":{"1005":n,...},"crc_errors":n,"bytes":n}
QJsonObject rtcmCountsJson(const Rtcm3Counts& counts);
/// Counts plus per-type rate_hz / age_s, bytes_per_s, base position and baseline, warning, last_error.
QJsonObject rtcmDiagnosticsJson(const RtcmDiagnostics& d, double now_s);

} // namespace parkbot::gnss
