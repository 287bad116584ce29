#pragma once
// Turns a receiver's sentences and messages into one fix per navigation epoch (no Qt).
// An epoch is everything with the same UTC time: NMEA time fields, UBX NAV-PVT's UTC time, and
// UBX messages with the same iTOW. Untimed sentences (VTG, GSA) join the epoch in progress.
// Within an epoch the last position wins (as gpsd reports it); the fix class comes from the most
// specific source (GGA / GNS / NAV-PVT over RMC / GLL over VTG / GSA).

#include "parkbot/comms/gnss/fix_class.hpp"
#include "parkbot/comms/gnss/nmea.hpp"
#include "parkbot/comms/gnss/stream_splitter.hpp"
#include "parkbot/comms/gnss/ubx.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::gnss {

struct GnssFix {
    std::optional<NmeaDate> date;        ///< UTC date, when the receiver told it
    TimeOfDayMs time_ms = 0;             ///< UTC time of day
    std::optional<double> lat_deg, lon_deg, height_msl_m; ///< WGS84; empty without a position
    FixClass fix = FixClass::None;
    std::optional<double> hacc_m;        ///< 1-sigma horizontal accuracy (UBX hAcc, else GST)
    std::optional<double> speed_mps, course_deg; ///< over ground; course clockwise from north
    std::optional<int> satellites;
    std::optional<double> hdop;
    std::optional<double> correction_age_s;
    bool from_nmea = false, from_ubx = false;
};

/// "2019-04-12T00:39:56.000Z", or "00:39:56.000Z" without a date.
std::string isoTime(const GnssFix& fix);

class GnssEpochAssembler {
public:
    /// GPS-UTC leap seconds assumed for UBX messages seen before any NAV-PVT gave the UTC time.
    static constexpr int kAssumedLeapSeconds = 18;

    /// Adds one frame (comments and RTCM are ignored); returns the epochs it completed.
    std::vector<GnssFix> add(const GnssFrame& frame);
    /// Adds one parsed NMEA sentence / UBX NAV message.
    std::vector<GnssFix> add(const NmeaSentence& s);
    std::vector<GnssFix> add(const UbxNavPvt& pvt);
    std::vector<GnssFix> add(const UbxNavHpposllh& hp);
    /// End of stream: the epoch in progress, if it has anything.
    std::optional<GnssFix> finish();

    /// Sentences / messages used, by name ("GGA", "UBX-NAV-PVT", ...), and decode errors.
    const std::map<std::string, std::uint64_t>& counts() const { return counts_; }
    std::uint64_t decodeErrors() const { return decodeErrors_; }
    const std::string& lastError() const { return lastError_; }

private:
    struct Epoch {
        std::optional<TimeOfDayMs> key;
        GnssFix fix;
        int fixRank = 0, haccRank = 0;
        bool hasPosition = false; ///< at least one position-type message (even an invalid one)
        std::optional<std::uint32_t> itow;
    };
    void beginAt(TimeOfDayMs key, std::vector<GnssFix>& out);
    void setFix(FixClass c, int rank);
    void setHacc(double m, int rank);
    void setPosition(double lat, double lon, std::optional<double> height);
    void setDate(const NmeaDate& d);
    TimeOfDayMs keyForItow(std::uint32_t itow) const;
    void flush(std::vector<GnssFix>& out);

    Epoch cur_;
    std::optional<NmeaDate> lastDate_;
    std::optional<TimeOfDayMs> lastKey_;
    std::optional<std::uint32_t> pvtItow_;
    TimeOfDayMs pvtKey_ = 0;
    std::map<std::string, std::uint64_t> counts_;
    std::uint64_t decodeErrors_ = 0;
    std::string lastError_;
};

/// Decodes a whole byte stream (e.g. a log file) into fixes.
std::vector<GnssFix> decodeGnssStream(std::string_view bytes, SplitterStats* stats = nullptr);

} // namespace parkbot::gnss
