#include "parkbot/comms/gnss/rtcm_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace parkbot::gnss {

std::vector<GnssFrame> RtcmDiagnostics::addBytes(std::string_view bytes, double now_s)
{
    std::vector<GnssFrame> rtcm;
    for (GnssFrame& f : splitter_.feed(bytes))
        if (f.kind == FrameKind::Rtcm3) {
            addFrame(f.bytes, now_s);
            rtcm.push_back(std::move(f));
        }
    return rtcm;
}

void RtcmDiagnostics::addFrame(std::string_view frame, double now_s)
{
    if (frame.size() < 6)
        return;
    const std::span<const std::uint8_t> payload(reinterpret_cast<const std::uint8_t*>(frame.data()) + 3,
                                                frame.size() - 6);
    frameBytes_ += frame.size();
    lastFrame_s_ = now_s;
    const auto type = rtcm3MessageType(payload);
    if (!type)
        return; // empty keep-alive frame
    RtcmTypeStats& s = types_[*type];
    if (s.count == 0)
        s.first_s = now_s;
    ++s.count;
    s.bytes += frame.size();
    s.last_s = now_s;
    if (auto id = rtcm3StationId(payload))
        s.station_id = id;
    recent_.push_back({now_s, *type, frame.size()});
    prune(now_s);
    s.rate_hz = rate_hz(*type, now_s);
    if (*type == 1005 || *type == 1006) {
        std::string error;
        if (auto p = decodeStationPosition(payload, &error))
            base_ = p;
        else
            lastError_ = error;
    }
}

void RtcmDiagnostics::prune(double now_s) const
{
    const auto keep = std::find_if(recent_.begin(), recent_.end(),
                                   [&](const Sample& s) { return s.t_s > now_s - kWindowS; });
    recent_.erase(recent_.begin(), keep);
}

void RtcmDiagnostics::setRobotPosition(double lat_deg, double lon_deg, double height_m)
{
    robot_ = Geodetic{lat_deg, lon_deg, height_m};
}

std::optional<double> RtcmDiagnostics::age_s(int type, double now_s) const
{
    const auto it = types_.find(type);
    if (it == types_.end())
        return std::nullopt;
    return now_s - it->second.last_s;
}

double RtcmDiagnostics::rate_hz(int type, double now_s) const
{
    prune(now_s);
    std::size_t n = 0;
    for (const Sample& s : recent_)
        n += s.type == type;
    const auto it = types_.find(type);
    if (it == types_.end())
        return 0;
    // Before a full window has passed, divide by the time actually observed.
    const double span = std::min(kWindowS, std::max(now_s - it->second.first_s, 1.0));
    return static_cast<double>(n) / span;
}

double RtcmDiagnostics::bytesPerSecond(double now_s) const
{
    prune(now_s);
    std::size_t b = 0;
    for (const Sample& s : recent_)
        b += s.bytes;
    double first = now_s;
    for (const auto& [t, s] : types_)
        first = std::min(first, s.first_s);
    const double span = std::min(kWindowS, std::max(now_s - first, 1.0));
    return static_cast<double>(b) / span;
}

std::optional<Geodetic> RtcmDiagnostics::baseGeodetic() const
{
    if (!base_)
        return std::nullopt;
    return ecefToGeodetic(base_->ecef_x_m, base_->ecef_y_m, base_->ecef_z_m);
}

std::optional<double> RtcmDiagnostics::baselineM() const
{
    if (!base_ || !robot_)
        return std::nullopt;
    double x = 0, y = 0, z = 0;
    geodeticToEcef(*robot_, &x, &y, &z);
    return std::sqrt((x - base_->ecef_x_m) * (x - base_->ecef_x_m) + (y - base_->ecef_y_m) * (y - base_->ecef_y_m) +
                     (z - base_->ecef_z_m) * (z - base_->ecef_z_m));
}

std::string RtcmDiagnostics::warning(double now_s) const
{
    std::string w;
    if (const auto d = baselineM(); d && *d > kMaxBaselineM) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "base station is %.1f km from the robot (more than 10 km: RTK may not fix)",
                      *d / 1000.0);
        w = buf;
    }
    if (lastFrame_s_ >= 0 && now_s - lastFrame_s_ > 5.0) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "no corrections for %.0f s", now_s - lastFrame_s_);
        if (!w.empty())
            w += "; ";
        w += buf;
    }
    return w;
}

Rtcm3Counts RtcmDiagnostics::counts() const
{
    Rtcm3Counts c;
    for (const auto& [type, s] : types_)
        c.messages[type] = s.count;
    c.crc_errors = splitter_.stats().rtcm3_crc_errors;
    c.bytes = splitter_.stats().bytes;
    c.frame_bytes = frameBytes_;
    return c;
}

Rtcm3Counts countRtcm3(std::string_view bytes)
{
    GnssStreamSplitter splitter;
    Rtcm3Counts c;
    auto take = [&](const std::vector<GnssFrame>& frames) {
        for (const GnssFrame& f : frames) {
            if (f.kind != FrameKind::Rtcm3)
                continue;
            c.frame_bytes += f.bytes.size();
            const std::span<const std::uint8_t> payload(reinterpret_cast<const std::uint8_t*>(f.bytes.data()) + 3,
                                                        f.bytes.size() - 6);
            if (auto t = rtcm3MessageType(payload))
                ++c.messages[*t];
        }
    };
    take(splitter.feed(bytes));
    take(splitter.finish());
    c.crc_errors = splitter.stats().rtcm3_crc_errors;
    c.bytes = splitter.stats().bytes;
    return c;
}

} // namespace parkbot::gnss
