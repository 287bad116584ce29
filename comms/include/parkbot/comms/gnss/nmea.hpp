#pragma once
// NMEA 0183 sentences as pure functions over one line of text (no Qt).
// Supported: GGA, RMC, VTG, GST, GSA, GNS, GLL, ZDA from any talker (GP, GN, GL, GA, GB, ...).
// Other sentences with a valid checksum parse as NmeaSentence with kind Other.

#include "parkbot/comms/gnss/fix_class.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace parkbot::gnss {

/// UTC time of day in milliseconds [0, 86'400'000).
using TimeOfDayMs = std::int64_t;

struct NmeaDate {
    int year = 0;  ///< four digits
    int month = 0; ///< 1..12
    int day = 0;   ///< 1..31
};

struct Gga {
    std::optional<TimeOfDayMs> time;
    std::optional<double> lat_deg, lon_deg; ///< WGS84, north / east positive
    int quality = 0;                        ///< 0 none, 1 GPS, 2 DGPS, 3 PPS, 4 RTK fixed, 5 RTK float, 6 estimated
    std::optional<int> satellites;
    std::optional<double> hdop;
    std::optional<double> altitude_msl_m, geoid_separation_m;
    std::optional<double> correction_age_s; ///< age of differential corrections
    std::optional<int> station_id;
};

struct Rmc {
    std::optional<TimeOfDayMs> time;
    bool valid = false; ///< status A
    std::optional<double> lat_deg, lon_deg;
    std::optional<double> speed_mps, course_deg; ///< over ground, course true north clockwise
    std::optional<NmeaDate> date;
    char mode = 0; ///< FAA mode letter (NMEA 2.3+): A D E F M N P R S, 0 when absent
};

struct Vtg {
    std::optional<double> course_deg, speed_mps;
    char mode = 0;
};

struct Gst {
    std::optional<TimeOfDayMs> time;
    std::optional<double> rms_m;
    std::optional<double> lat_sigma_m, lon_sigma_m, alt_sigma_m; ///< 1-sigma errors
};

struct Gsa {
    char selection = 0; ///< M manual, A automatic
    int fix_type = 0;   ///< 1 none, 2 2D, 3 3D
    std::vector<int> satellites;
    std::optional<double> pdop, hdop, vdop;
    std::optional<int> system_id; ///< NMEA 4.1 GNSS system id
};

struct Gns {
    std::optional<TimeOfDayMs> time;
    std::optional<double> lat_deg, lon_deg;
    std::string modes; ///< one letter per constellation (GPS, GLONASS, Galileo, BeiDou, ...)
    std::optional<int> satellites;
    std::optional<double> hdop, altitude_msl_m, geoid_separation_m, correction_age_s;
    std::optional<int> station_id;
};

struct Gll {
    std::optional<double> lat_deg, lon_deg;
    std::optional<TimeOfDayMs> time;
    bool valid = false;
    char mode = 0;
};

struct Zda {
    std::optional<TimeOfDayMs> time;
    std::optional<NmeaDate> date;
};

enum class NmeaKind { Gga, Rmc, Vtg, Gst, Gsa, Gns, Gll, Zda, Other };

struct NmeaSentence {
    std::string talker; ///< "GP", "GN", ... ; "P" for proprietary sentences
    std::string type;   ///< "GGA", ...
    NmeaKind kind = NmeaKind::Other;
    Gga gga;
    Rmc rmc;
    Vtg vtg;
    Gst gst;
    Gsa gsa;
    Gns gns;
    Gll gll;
    Zda zda;
};

struct NmeaResult {
    std::optional<NmeaSentence> sentence;
    std::string error; ///< what is wrong, when sentence is empty
};

/// XOR of the characters between '$' and '*'.
std::uint8_t nmeaChecksum(std::string_view body);
/// Parses one sentence "$TTSSS,...*HH" (trailing CR/LF allowed). The checksum is required.
NmeaResult parseNmea(std::string_view line);

/// Fix class from a GGA quality (6 = estimated gives None: no satellite fix).
FixClass fixClassFromGgaQuality(int quality);
/// Fix class from an FAA mode letter (RMC, VTG, GLL, GNS), nullopt when the letter is unknown.
std::optional<FixClass> fixClassFromModeLetter(char mode);
/// Best fix class over a GNS mode string (one letter per constellation).
std::optional<FixClass> fixClassFromGnsModes(std::string_view modes);

/// Builds a GGA sentence for NTRIP casters that need the rover position (quality 1, checksummed, CRLF).
std::string makeGga(double lat_deg, double lon_deg, double altitude_msl_m, TimeOfDayMs time);

} // namespace parkbot::gnss
