#include "parkbot/comms/gnss/epoch_assembler.hpp"

#include <cmath>
#include <cstdio>

namespace parkbot::gnss {
namespace {

constexpr TimeOfDayMs kDayMs = 86'400'000;

TimeOfDayMs wrapDay(TimeOfDayMs t)
{
    return ((t % kDayMs) + kDayMs) % kDayMs;
}

// Days since 1970-01-01 and back (Howard Hinnant's civil calendar algorithms).
long daysFromCivil(int y, int m, int d)
{
    y -= m <= 2;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const long yoe = y - era * 400;
    const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

NmeaDate civilFromDays(long z)
{
    z += 719468;
    const long era = (z >= 0 ? z : z - 146096) / 146097;
    const long doe = z - era * 146097;
    const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const long mp = (5 * doy + 2) / 153;
    const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
    const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
    return {static_cast<int>(yoe + era * 400 + (m <= 2)), m, d};
}

constexpr int kRankWeak = 1, kRankMode = 2, kRankStrong = 3;

} // namespace

std::string isoTime(const GnssFix& f)
{
    const TimeOfDayMs t = wrapDay(f.time_ms);
    char buf[48];
    const int hh = static_cast<int>(t / 3'600'000), mm = static_cast<int>(t / 60'000 % 60),
              ss = static_cast<int>(t / 1000 % 60), ms = static_cast<int>(t % 1000);
    if (f.date)
        std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", f.date->year, f.date->month,
                      f.date->day, hh, mm, ss, ms);
    else
        std::snprintf(buf, sizeof buf, "%02d:%02d:%02d.%03dZ", hh, mm, ss, ms);
    return buf;
}

void GnssEpochAssembler::flush(std::vector<GnssFix>& out)
{
    if (cur_.key && cur_.hasPosition) {
        GnssFix f = cur_.fix;
        f.time_ms = *cur_.key;
        if (!f.date && lastDate_) {
            // Past midnight without a new date: the day after the last one the receiver gave.
            if (lastKey_ && *cur_.key + kDayMs / 2 < *lastKey_)
                lastDate_ = civilFromDays(daysFromCivil(lastDate_->year, lastDate_->month, lastDate_->day) + 1);
            f.date = lastDate_;
        }
        if (f.date)
            lastDate_ = f.date;
        lastKey_ = cur_.key;
        out.push_back(std::move(f));
    }
    cur_ = Epoch{};
}

void GnssEpochAssembler::beginAt(TimeOfDayMs key, std::vector<GnssFix>& out)
{
    if (cur_.key && *cur_.key != key)
        flush(out);
    cur_.key = key;
}

void GnssEpochAssembler::setFix(FixClass c, int rank)
{
    if (rank >= cur_.fixRank) {
        cur_.fix.fix = c;
        cur_.fixRank = rank;
    }
}

void GnssEpochAssembler::setHacc(double m, int rank)
{
    if (rank >= cur_.haccRank && std::isfinite(m)) {
        cur_.fix.hacc_m = m;
        cur_.haccRank = rank;
    }
}

void GnssEpochAssembler::setPosition(double lat, double lon, std::optional<double> height)
{
    cur_.fix.lat_deg = lat;
    cur_.fix.lon_deg = lon;
    if (height)
        cur_.fix.height_msl_m = height;
}

void GnssEpochAssembler::setDate(const NmeaDate& d)
{
    cur_.fix.date = d;
}

std::vector<GnssFix> GnssEpochAssembler::add(const NmeaSentence& s)
{
    std::vector<GnssFix> out;
    ++counts_[s.type];
    switch (s.kind) {
    case NmeaKind::Gga: {
        const Gga& g = s.gga;
        if (!g.time)
            break;
        beginAt(*g.time, out);
        cur_.hasPosition = true;
        cur_.fix.from_nmea = true;
        setFix(g.lat_deg ? fixClassFromGgaQuality(g.quality) : FixClass::None, kRankStrong);
        if (g.quality != 0 && g.lat_deg)
            setPosition(*g.lat_deg, *g.lon_deg, g.altitude_msl_m);
        if (g.satellites)
            cur_.fix.satellites = g.satellites;
        if (g.hdop)
            cur_.fix.hdop = g.hdop;
        if (g.correction_age_s)
            cur_.fix.correction_age_s = g.correction_age_s;
        break;
    }
    case NmeaKind::Gns: {
        const Gns& g = s.gns;
        if (!g.time)
            break;
        beginAt(*g.time, out);
        cur_.hasPosition = true;
        cur_.fix.from_nmea = true;
        const FixClass c = g.lat_deg ? fixClassFromGnsModes(g.modes).value_or(FixClass::None) : FixClass::None;
        setFix(c, kRankStrong);
        if (c != FixClass::None)
            setPosition(*g.lat_deg, *g.lon_deg, g.altitude_msl_m);
        if (g.satellites)
            cur_.fix.satellites = g.satellites;
        if (g.correction_age_s)
            cur_.fix.correction_age_s = g.correction_age_s;
        break;
    }
    case NmeaKind::Rmc: {
        const Rmc& r = s.rmc;
        if (!r.time)
            break;
        beginAt(*r.time, out);
        cur_.hasPosition = true;
        cur_.fix.from_nmea = true;
        if (r.date)
            setDate(*r.date);
        FixClass c = FixClass::None;
        if (r.valid && r.lat_deg)
            c = r.mode ? fixClassFromModeLetter(r.mode).value_or(FixClass::Single) : FixClass::Single;
        setFix(c, kRankMode);
        if (c != FixClass::None)
            setPosition(*r.lat_deg, *r.lon_deg, std::nullopt);
        if (r.valid) {
            if (r.speed_mps)
                cur_.fix.speed_mps = r.speed_mps;
            if (r.course_deg)
                cur_.fix.course_deg = r.course_deg;
        }
        break;
    }
    case NmeaKind::Gll: {
        const Gll& g = s.gll;
        if (!g.time)
            break;
        beginAt(*g.time, out);
        cur_.hasPosition = true;
        cur_.fix.from_nmea = true;
        FixClass c = FixClass::None;
        if (g.valid && g.lat_deg)
            c = g.mode ? fixClassFromModeLetter(g.mode).value_or(FixClass::Single) : FixClass::Single;
        setFix(c, kRankMode);
        if (c != FixClass::None)
            setPosition(*g.lat_deg, *g.lon_deg, std::nullopt);
        break;
    }
    case NmeaKind::Vtg:
        if (s.vtg.mode)
            if (auto c = fixClassFromModeLetter(s.vtg.mode))
                setFix(*c, kRankWeak);
        if (s.vtg.speed_mps && !cur_.fix.speed_mps)
            cur_.fix.speed_mps = s.vtg.speed_mps;
        if (s.vtg.course_deg && !cur_.fix.course_deg)
            cur_.fix.course_deg = s.vtg.course_deg;
        break;
    case NmeaKind::Gsa:
        if (s.gsa.fix_type == 1)
            setFix(FixClass::None, kRankWeak);
        if (s.gsa.hdop && !cur_.fix.hdop)
            cur_.fix.hdop = s.gsa.hdop;
        break;
    case NmeaKind::Gst:
        if (s.gst.time)
            beginAt(*s.gst.time, out);
        if (s.gst.lat_sigma_m && s.gst.lon_sigma_m)
            setHacc(std::hypot(*s.gst.lat_sigma_m, *s.gst.lon_sigma_m), kRankWeak);
        break;
    case NmeaKind::Zda:
        if (s.zda.time)
            beginAt(*s.zda.time, out);
        if (s.zda.date)
            setDate(*s.zda.date);
        break;
    case NmeaKind::Other:
        break;
    }
    return out;
}

TimeOfDayMs GnssEpochAssembler::keyForItow(std::uint32_t itow) const
{
    if (pvtItow_)
        return wrapDay(pvtKey_ + (static_cast<TimeOfDayMs>(itow) - static_cast<TimeOfDayMs>(*pvtItow_)));
    return wrapDay(static_cast<TimeOfDayMs>(itow) - kAssumedLeapSeconds * 1000);
}

std::vector<GnssFix> GnssEpochAssembler::add(const UbxNavPvt& pvt)
{
    std::vector<GnssFix> out;
    ++counts_["UBX-NAV-PVT"];
    TimeOfDayMs key;
    if (pvt.valid_time) {
        const double ms = pvt.hour * 3'600'000.0 + pvt.minute * 60'000.0 + pvt.second * 1000.0 + pvt.nano * 1e-6;
        key = wrapDay(std::llround(ms / 10.0) * 10); // NMEA carries hundredths: match its epochs
        pvtItow_ = pvt.itow_ms;
        pvtKey_ = key;
    } else {
        key = keyForItow(pvt.itow_ms);
    }
    beginAt(key, out);
    cur_.itow = pvt.itow_ms;
    cur_.hasPosition = true;
    cur_.fix.from_ubx = true;
    if (pvt.valid_date && pvt.year >= 1980 && pvt.month >= 1 && pvt.month <= 12 && pvt.day >= 1 && pvt.day <= 31)
        setDate(NmeaDate{pvt.year, pvt.month, pvt.day});
    const FixClass c = fixClassOf(pvt);
    setFix(c, kRankStrong);
    if (c != FixClass::None) {
        setPosition(pvt.lat_deg, pvt.lon_deg, pvt.height_msl_m);
        setHacc(pvt.hacc_m, kRankMode);
        cur_.fix.speed_mps = pvt.ground_speed_mps;
        cur_.fix.course_deg = pvt.head_mot_deg;
        cur_.fix.satellites = pvt.satellites;
    }
    return out;
}

std::vector<GnssFix> GnssEpochAssembler::add(const UbxNavHpposllh& hp)
{
    std::vector<GnssFix> out;
    ++counts_["UBX-NAV-HPPOSLLH"];
    if (!(cur_.itow && *cur_.itow == hp.itow_ms))
        beginAt(keyForItow(hp.itow_ms), out);
    cur_.itow = hp.itow_ms;
    cur_.fix.from_ubx = true;
    if (!hp.invalid && cur_.fix.fix != FixClass::None) {
        cur_.hasPosition = true;
        setPosition(hp.lat_deg, hp.lon_deg, hp.height_msl_m);
        setHacc(hp.hacc_m, kRankStrong);
    }
    return out;
}

std::vector<GnssFix> GnssEpochAssembler::add(const GnssFrame& frame)
{
    if (frame.kind == FrameKind::Nmea) {
        NmeaResult r = parseNmea(frame.bytes);
        if (r.sentence)
            return add(*r.sentence);
        ++decodeErrors_;
        lastError_ = r.error;
        return {};
    }
    if (frame.kind != FrameKind::Ubx || frame.bytes.size() < 8)
        return {};
    const auto* p = reinterpret_cast<const std::uint8_t*>(frame.bytes.data());
    const std::span<const std::uint8_t> payload(p + 6, frame.bytes.size() - 8);
    if (p[2] != kUbxClassNav)
        return {};
    std::string error;
    if (p[3] == kUbxNavPvt) {
        if (auto v = decodeNavPvt(payload, &error))
            return add(*v);
    } else if (p[3] == kUbxNavHpposllh) {
        if (auto v = decodeNavHpposllh(payload, &error))
            return add(*v);
    } else {
        return {};
    }
    ++decodeErrors_;
    lastError_ = error;
    return {};
}

std::optional<GnssFix> GnssEpochAssembler::finish()
{
    std::vector<GnssFix> out;
    flush(out);
    if (out.empty())
        return std::nullopt;
    return out.front();
}

std::vector<GnssFix> decodeGnssStream(std::string_view bytes, SplitterStats* stats)
{
    GnssStreamSplitter splitter;
    GnssEpochAssembler assembler;
    std::vector<GnssFix> fixes;
    auto take = [&](const std::vector<GnssFrame>& frames) {
        for (const GnssFrame& f : frames)
            for (GnssFix& fix : assembler.add(f))
                fixes.push_back(std::move(fix));
    };
    take(splitter.feed(bytes));
    take(splitter.finish());
    if (auto last = assembler.finish())
        fixes.push_back(std::move(*last));
    if (stats)
        *stats = splitter.stats();
    return fixes;
}

} // namespace parkbot::gnss
