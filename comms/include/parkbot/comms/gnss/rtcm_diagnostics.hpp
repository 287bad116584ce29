#pragma once
// What an operator reads at a glance about a correction stream (no Qt): message types with
// counts, rates and ages, the base station's position and its distance to the robot, bytes/s,
// CRC errors and the last error. Time is passed in by the caller (seconds, any monotonic clock).

#include "parkbot/comms/gnss/rtcm3.hpp"
#include "parkbot/comms/gnss/stream_splitter.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace parkbot::gnss {

/// Beyond this baseline RTK degrades (the paper keeps the base within 10 km).
inline constexpr double kMaxBaselineM = 10'000.0;

struct RtcmTypeStats {
    std::uint64_t count = 0;
    std::uint64_t bytes = 0;
    double first_s = 0, last_s = 0;
    double rate_hz = 0; ///< messages per second over the recent window
    std::optional<int> station_id;
};

class RtcmDiagnostics {
public:
    /// Window over which rates and bytes/s are computed.
    static constexpr double kWindowS = 10.0;

    /// Feeds raw stream bytes received at now_s (splits, counts, keeps the base position);
    /// returns the CRC-clean RTCM 3 frames they completed.
    std::vector<GnssFrame> addBytes(std::string_view bytes, double now_s);
    /// Records one CRC-clean frame (0xD3 ... CRC) received at now_s.
    void addFrame(std::string_view frame, double now_s);
    void setError(std::string message) { lastError_ = std::move(message); }
    void setRobotPosition(double lat_deg, double lon_deg, double height_m);

    const std::map<int, RtcmTypeStats>& types() const { return types_; }
    /// Seconds since the last message of that type (nullopt if never seen).
    std::optional<double> age_s(int type, double now_s) const;
    /// Message rate of a type at now_s over the last window.
    double rate_hz(int type, double now_s) const;
    double bytesPerSecond(double now_s) const;
    const std::optional<RtcmStationPosition>& basePosition() const { return base_; }
    std::optional<Geodetic> baseGeodetic() const;
    /// Straight-line distance base-robot (m), when both are known.
    std::optional<double> baselineM() const;
    /// Human-readable warnings (baseline > 10 km, stale stream).
    std::string warning(double now_s) const;
    const std::string& lastError() const { return lastError_; }
    Rtcm3Counts counts() const;
    const SplitterStats& splitterStats() const { return splitter_.stats(); }

private:
    struct Sample {
        double t_s;
        int type;
        std::size_t bytes;
    };
    void prune(double now_s) const;

    GnssStreamSplitter splitter_;
    std::map<int, RtcmTypeStats> types_;
    mutable std::vector<Sample> recent_; ///< within the window, oldest first
    std::optional<RtcmStationPosition> base_;
    std::optional<Geodetic> robot_;
    std::string lastError_;
    std::uint64_t frameBytes_ = 0;
    double lastFrame_s_ = -1;
};

/// Counts the RTCM 3 messages of a whole byte stream (anything else in it is skipped).
Rtcm3Counts countRtcm3(std::string_view bytes);

} // namespace parkbot::gnss
