#pragma once
// A small MCAP writer (https://mcap.dev/spec, version 0): magic, Header, Schema and Channel
// records, Message records, DataEnd, a summary section (Schema, Channel, Statistics) and the
// Footer, then the magic again. Unchunked and unindexed: Foxglove and Lichtblick open it,
// @mcap/core reads it (tests/records). No Debian package ships an MCAP library.

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace parkbot::records {

class McapWriter {
public:
    /// Creates path; throws parkbot::Error naming it when it cannot.
    McapWriter(const std::string& path, const std::string& profile, const std::string& library);
    ~McapWriter();

    /// Registers a JSON Schema (encoding "jsonschema"); returns its id.
    std::uint16_t addSchema(const std::string& name, const std::string& jsonSchema);
    /// Registers a JSON-encoded channel on topic; returns its id.
    std::uint16_t addChannel(std::uint16_t schemaId, const std::string& topic);
    /// One message; logTime_ns since the UNIX epoch.
    void write(std::uint16_t channelId, std::uint64_t logTime_ns, const std::string& json);
    /// Writes DataEnd, the summary and the footer; throws when the file could not be written.
    void finish();

    std::uint64_t messages(std::uint16_t channelId) const;

private:
    struct Schema { std::uint16_t id; std::string name, data; };
    struct Channel { std::uint16_t id, schemaId; std::string topic; };
    void record(std::uint8_t opcode, const std::string& body);
    std::string schemaRecord(const Schema& s) const;
    std::string channelRecord(const Channel& c) const;

    std::string path_;
    std::ofstream out_;
    std::uint64_t offset_ = 0;
    std::vector<Schema> schemas_;
    std::vector<Channel> channels_;
    std::map<std::uint16_t, std::uint64_t> counts_;
    std::map<std::uint16_t, std::uint32_t> sequence_;
    std::uint64_t total_ = 0, firstTime_ = 0, lastTime_ = 0;
    bool finished_ = false;
};

} // namespace parkbot::records
