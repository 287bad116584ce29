#pragma once
// RTCM 2 framing (no Qt), enough to count and identify the messages of an RTCM 2.x stream, as
// older NTRIP mountpoints (e.g. SAPOS "EPS", RTCM 2.3) still send. Parkbot relays RTCM 3; this
// lets the diagnostics say what an RTCM 2 stream carries instead of reporting garbage.
// Wire format: bytes 01xxxxxx carrying 6 bits each, least significant first; 30-bit words of
// 24 data bits + 6 parity bits (GPS ICD-200 parity), data inverted when the previous word's
// D30 is set; a message is a header of two words (preamble 0x66, type, station, Z-count,
// sequence, length N) and N data words.

#include <cstdint>
#include <span>
#include <vector>

namespace parkbot::gnss {

struct Rtcm2Message {
    int type = 0;           ///< 1..63
    int station_id = 0;     ///< 0..1023
    double zcount_s = 0;    ///< modified Z-count, seconds into the hour (0.6 s units)
    int sequence = 0;       ///< 0..7
    int health = 0;         ///< station health 0..7
    std::vector<std::uint32_t> data_words; ///< the N data words' 24 data bits
};

struct Rtcm2Stats {
    std::uint64_t bytes = 0;
    std::uint64_t messages = 0;
    std::uint64_t non_data_bytes = 0; ///< bytes that are not 01xxxxxx
    std::uint64_t parity_losses = 0;  ///< synchronisation lost on a parity error
};

class Rtcm2Framer {
public:
    std::vector<Rtcm2Message> feed(std::span<const std::uint8_t> bytes);
    const Rtcm2Stats& stats() const { return stats_; }

private:
    void feedByte(std::uint8_t c, std::vector<Rtcm2Message>& out);

    std::uint32_t word_ = 0; ///< bits 31-30: previous D29*, D30*; 29-6 data; 5-0 parity
    int offset_ = 0;
    bool locked_ = false;
    std::vector<std::uint32_t> words_;
    Rtcm2Stats stats_;
};

/// The six parity bits D25..D30 the GPS ICD computes for a word laid out as above.
unsigned rtcm2Parity(std::uint32_t word);

} // namespace parkbot::gnss
