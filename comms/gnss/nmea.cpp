// NMEA 0183 parsing: split on commas, every field optional (empty = unknown).
#include "parkbot/comms/gnss/nmea.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace parkbot::gnss {
namespace {

constexpr double kKnotToMps = 1852.0 / 3600.0;

std::vector<std::string_view> splitFields(std::string_view s)
{
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == ',') {
            out.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    }
    return out;
}

std::optional<double> toDouble(std::string_view f)
{
    if (f.empty())
        return std::nullopt;
    double v = 0;
    const auto* end = f.data() + f.size();
    auto [p, ec] = std::from_chars(f.data(), end, v);
    if (ec != std::errc() || p != end || !std::isfinite(v))
        return std::nullopt;
    return v;
}

/// A ground speed a receiver can report, m/s; anything else (1e308 kn: a damaged sentence with a
/// good checksum, or a faulty receiver) reads as unknown.
std::optional<double> plausibleSpeed_mps(std::optional<double> v_mps)
{
    constexpr double kMaxGroundSpeed_mps = 600.0; // over twice an airliner's; a lawn robot drives 0.5
    return v_mps && *v_mps >= 0 && *v_mps <= kMaxGroundSpeed_mps ? v_mps : std::nullopt;
}

std::optional<int> toInt(std::string_view f)
{
    if (f.empty())
        return std::nullopt;
    int v = 0;
    const auto* end = f.data() + f.size();
    auto [p, ec] = std::from_chars(f.data(), end, v);
    if (ec != std::errc() || p != end)
        return std::nullopt;
    return v;
}

// hhmmss(.sss) -> ms of day
std::optional<TimeOfDayMs> toTime(std::string_view f)
{
    if (f.size() < 6)
        return std::nullopt;
    const auto hh = toInt(f.substr(0, 2)), mm = toInt(f.substr(2, 2));
    const auto ss = toDouble(f.substr(4));
    if (!hh || !mm || !ss || *hh < 0 || *hh > 23 || *mm < 0 || *mm > 59 || *ss < 0 || *ss >= 61)
        return std::nullopt;
    return static_cast<TimeOfDayMs>(*hh) * 3'600'000 + static_cast<TimeOfDayMs>(*mm) * 60'000 +
        static_cast<TimeOfDayMs>(std::llround(*ss * 1000.0));
}

// (d)ddmm.mmmm + hemisphere -> signed degrees
std::optional<double> toAngle(std::string_view value, std::string_view hemi, int degreeDigits)
{
    if (value.empty() || hemi.size() != 1)
        return std::nullopt;
    const auto dot = value.find('.');
    const std::size_t intLen = dot == std::string_view::npos ? value.size() : dot;
    if (intLen < 3)
        return std::nullopt;
    // Degrees are everything before the two minute digits (some receivers drop the leading zero).
    if (intLen - 2 > static_cast<std::size_t>(degreeDigits))
        return std::nullopt;
    const auto deg = toInt(value.substr(0, intLen - 2));
    const auto min = toDouble(value.substr(intLen - 2));
    if (!deg || !min || *deg < 0 || *min < 0 || *min >= 60)
        return std::nullopt;
    double v = *deg + *min / 60.0;
    const char h = hemi[0];
    const bool latitude = degreeDigits == 2;
    if (latitude ? (h != 'N' && h != 'S') : (h != 'E' && h != 'W'))
        return std::nullopt;
    if (h == 'S' || h == 'W')
        v = -v;
    if (std::abs(v) > (latitude ? 90.0 : 180.0))
        return std::nullopt;
    return v;
}

std::string_view at(const std::vector<std::string_view>& f, std::size_t i)
{
    return i < f.size() ? f[i] : std::string_view{};
}

char letter(std::string_view f)
{
    return f.size() == 1 ? f[0] : 0;
}

std::optional<NmeaDate> toDate(std::string_view ddmmyy)
{
    if (ddmmyy.size() != 6)
        return std::nullopt;
    const auto d = toInt(ddmmyy.substr(0, 2)), m = toInt(ddmmyy.substr(2, 2)), y = toInt(ddmmyy.substr(4, 2));
    if (!d || !m || !y || *d < 1 || *d > 31 || *m < 1 || *m > 12)
        return std::nullopt;
    // Two-digit years: 80..99 are the 1900s (GPS started 1980), the rest 2000s.
    return NmeaDate{*y >= 80 ? 1900 + *y : 2000 + *y, *m, *d};
}

void parseGga(const std::vector<std::string_view>& f, Gga& g)
{
    g.time = toTime(at(f, 1));
    g.lat_deg = toAngle(at(f, 2), at(f, 3), 2);
    g.lon_deg = toAngle(at(f, 4), at(f, 5), 3);
    g.quality = toInt(at(f, 6)).value_or(0);
    g.satellites = toInt(at(f, 7));
    g.hdop = toDouble(at(f, 8));
    g.altitude_msl_m = toDouble(at(f, 9));
    g.geoid_separation_m = toDouble(at(f, 11));
    g.correction_age_s = toDouble(at(f, 13));
    g.station_id = toInt(at(f, 14));
    if (!g.lat_deg || !g.lon_deg) {
        g.lat_deg.reset();
        g.lon_deg.reset();
    }
}

void parseRmc(const std::vector<std::string_view>& f, Rmc& r)
{
    r.time = toTime(at(f, 1));
    r.valid = at(f, 2) == "A";
    r.lat_deg = toAngle(at(f, 3), at(f, 4), 2);
    r.lon_deg = toAngle(at(f, 5), at(f, 6), 3);
    if (auto kn = toDouble(at(f, 7)))
        r.speed_mps = plausibleSpeed_mps(*kn * kKnotToMps);
    r.course_deg = toDouble(at(f, 8));
    r.date = toDate(at(f, 9));
    r.mode = letter(at(f, 12));
    if (!r.lat_deg || !r.lon_deg) {
        r.lat_deg.reset();
        r.lon_deg.reset();
    }
}

void parseVtg(const std::vector<std::string_view>& f, Vtg& v)
{
    v.course_deg = toDouble(at(f, 1));
    if (auto kmh = toDouble(at(f, 7)))
        v.speed_mps = plausibleSpeed_mps(*kmh / 3.6);
    else if (auto kn = toDouble(at(f, 5)))
        v.speed_mps = plausibleSpeed_mps(*kn * kKnotToMps);
    v.mode = letter(at(f, 9));
}

void parseGst(const std::vector<std::string_view>& f, Gst& g)
{
    g.time = toTime(at(f, 1));
    g.rms_m = toDouble(at(f, 2));
    g.lat_sigma_m = toDouble(at(f, 6));
    g.lon_sigma_m = toDouble(at(f, 7));
    g.alt_sigma_m = toDouble(at(f, 8));
}

void parseGsa(const std::vector<std::string_view>& f, Gsa& g)
{
    g.selection = letter(at(f, 1));
    g.fix_type = toInt(at(f, 2)).value_or(0);
    for (std::size_t i = 3; i < 15; ++i)
        if (auto prn = toInt(at(f, i)))
            g.satellites.push_back(*prn);
    g.pdop = toDouble(at(f, 15));
    g.hdop = toDouble(at(f, 16));
    g.vdop = toDouble(at(f, 17));
    g.system_id = toInt(at(f, 18));
}

void parseGns(const std::vector<std::string_view>& f, Gns& g)
{
    g.time = toTime(at(f, 1));
    g.lat_deg = toAngle(at(f, 2), at(f, 3), 2);
    g.lon_deg = toAngle(at(f, 4), at(f, 5), 3);
    g.modes = std::string(at(f, 6));
    g.satellites = toInt(at(f, 7));
    g.hdop = toDouble(at(f, 8));
    g.altitude_msl_m = toDouble(at(f, 9));
    g.geoid_separation_m = toDouble(at(f, 10));
    g.correction_age_s = toDouble(at(f, 11));
    g.station_id = toInt(at(f, 12));
    if (!g.lat_deg || !g.lon_deg) {
        g.lat_deg.reset();
        g.lon_deg.reset();
    }
}

void parseGll(const std::vector<std::string_view>& f, Gll& g)
{
    g.lat_deg = toAngle(at(f, 1), at(f, 2), 2);
    g.lon_deg = toAngle(at(f, 3), at(f, 4), 3);
    g.time = toTime(at(f, 5));
    g.valid = at(f, 6) == "A";
    g.mode = letter(at(f, 7));
    if (!g.lat_deg || !g.lon_deg) {
        g.lat_deg.reset();
        g.lon_deg.reset();
    }
}

void parseZda(const std::vector<std::string_view>& f, Zda& z)
{
    z.time = toTime(at(f, 1));
    const auto d = toInt(at(f, 2)), m = toInt(at(f, 3)), y = toInt(at(f, 4));
    if (d && m && y && *d >= 1 && *d <= 31 && *m >= 1 && *m <= 12 && *y >= 1980 && *y < 2200)
        z.date = NmeaDate{*y, *m, *d};
}

int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

} // namespace

std::uint8_t nmeaChecksum(std::string_view body)
{
    std::uint8_t x = 0;
    for (char c : body)
        x ^= static_cast<std::uint8_t>(c);
    return x;
}

NmeaResult parseNmea(std::string_view line)
{
    NmeaResult result;
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n'))
        line.remove_suffix(1);
    if (line.empty() || line[0] != '$') {
        result.error = "NMEA sentence does not start with '$'";
        return result;
    }
    const auto star = line.rfind('*');
    if (star == std::string_view::npos || star + 3 != line.size()) {
        result.error = "NMEA sentence has no '*HH' checksum at its end";
        return result;
    }
    const int hi = hexValue(line[star + 1]), lo = hexValue(line[star + 2]);
    if (hi < 0 || lo < 0) {
        result.error = "NMEA checksum is not two hex digits";
        return result;
    }
    const std::string_view body = line.substr(1, star - 1);
    const std::uint8_t want = static_cast<std::uint8_t>(hi * 16 + lo);
    const std::uint8_t got = nmeaChecksum(body);
    if (want != got) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "NMEA checksum mismatch: sentence says %02X, computed %02X", want, got);
        result.error = buf;
        return result;
    }
    for (char c : body)
        if (c < 0x20 || c > 0x7e) {
            result.error = "NMEA sentence contains a non-printable character";
            return result;
        }
    const auto fields = splitFields(body);
    const std::string_view address = fields[0];
    NmeaSentence s;
    if (!address.empty() && address[0] == 'P') {
        s.talker = "P";
        s.type = std::string(address.substr(1));
    } else if (address.size() == 5) {
        s.talker = std::string(address.substr(0, 2));
        s.type = std::string(address.substr(2));
    } else {
        result.error = "NMEA address field '" + std::string(address) + "' is not talker + 3-letter type";
        return result;
    }
    const std::string& t = s.type;
    if (s.talker != "P") {
        if (t == "GGA") {
            s.kind = NmeaKind::Gga;
            parseGga(fields, s.gga);
        } else if (t == "RMC") {
            s.kind = NmeaKind::Rmc;
            parseRmc(fields, s.rmc);
        } else if (t == "VTG") {
            s.kind = NmeaKind::Vtg;
            parseVtg(fields, s.vtg);
        } else if (t == "GST") {
            s.kind = NmeaKind::Gst;
            parseGst(fields, s.gst);
        } else if (t == "GSA") {
            s.kind = NmeaKind::Gsa;
            parseGsa(fields, s.gsa);
        } else if (t == "GNS") {
            s.kind = NmeaKind::Gns;
            parseGns(fields, s.gns);
        } else if (t == "GLL") {
            s.kind = NmeaKind::Gll;
            parseGll(fields, s.gll);
        } else if (t == "ZDA") {
            s.kind = NmeaKind::Zda;
            parseZda(fields, s.zda);
        }
    }
    result.sentence = std::move(s);
    return result;
}

FixClass fixClassFromGgaQuality(int quality)
{
    switch (quality) {
    case 1: return FixClass::Single;
    case 2: return FixClass::Dgps;
    case 3: return FixClass::Single; // PPS: a plain fix in practice
    case 4: return FixClass::RtkFixed;
    case 5: return FixClass::RtkFloat;
    default: return FixClass::None; // 0 invalid, 6 estimated (dead reckoning), 7 manual, 8 simulator
    }
}

std::optional<FixClass> fixClassFromModeLetter(char mode)
{
    switch (mode) {
    case 'A': return FixClass::Single;
    case 'D': return FixClass::Dgps;
    case 'P': return FixClass::Dgps; // precise (military / SBAS-augmented)
    case 'F': return FixClass::RtkFloat;
    case 'R': return FixClass::RtkFixed;
    case 'E':
    case 'M':
    case 'S':
    case 'N': return FixClass::None;
    default: return std::nullopt;
    }
}

std::optional<FixClass> fixClassFromGnsModes(std::string_view modes)
{
    std::optional<FixClass> best;
    for (char m : modes)
        if (auto c = fixClassFromModeLetter(m); c && (!best || *c > *best))
            best = c;
    return best;
}

std::string makeGga(double lat_deg, double lon_deg, double altitude_msl_m, TimeOfDayMs time)
{
    const double alat = std::abs(lat_deg), alon = std::abs(lon_deg);
    const int latD = static_cast<int>(alat), lonD = static_cast<int>(alon);
    const double latM = (alat - latD) * 60.0, lonM = (alon - lonD) * 60.0;
    time = ((time % 86'400'000) + 86'400'000) % 86'400'000;
    const int hh = static_cast<int>(time / 3'600'000), mm = static_cast<int>(time / 60'000 % 60);
    const double ss = static_cast<double>(time % 60'000) / 1000.0;
    char body[160];
    std::snprintf(body, sizeof body, "GPGGA,%02d%02d%05.2f,%02d%010.7f,%c,%03d%010.7f,%c,1,12,1.0,%.3f,M,0.000,M,,",
                  hh, mm, ss, latD, latM, lat_deg < 0 ? 'S' : 'N', lonD, lonM, lon_deg < 0 ? 'W' : 'E',
                  altitude_msl_m);
    char out[200];
    std::snprintf(out, sizeof out, "$%s*%02X\r\n", body, nmeaChecksum(body));
    return out;
}

} // namespace parkbot::gnss
