#pragma once
// tlog files as QGroundControl and Mission Planner write them: each frame preceded by an
// 8-byte big-endian timestamp in microseconds since the Unix epoch. Pure C++.

#include "parkbot/comms/mavlink/parser.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace parkbot::comms::mavlink {

class TlogWriter {
public:
    /// Throws parkbot::Error naming the file when it cannot be created.
    explicit TlogWriter(const std::string& path);
    void write(std::uint64_t unixTime_us, const std::vector<std::uint8_t>& frameBytes);
    void flush();

private:
    std::string path_;
    std::ofstream out_;
};

struct TlogRecord {
    std::uint64_t unixTime_us = 0;
    Parser::Parsed parsed;
};

struct TlogContents {
    std::vector<TlogRecord> records;
    ParserStats stats; ///< crcErrors / bytesDiscarded count damaged records
};

/// Reads a tlog: timestamp + frame records; a damaged record is skipped byte by byte until
/// a timestamp followed by a valid frame is found again. Throws parkbot::Error when the
/// file cannot be read.
TlogContents readTlog(const std::string& path);
TlogContents parseTlog(const std::vector<std::uint8_t>& bytes);

} // namespace parkbot::comms::mavlink
