#include "parkbot/records/mcap_writer.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>

namespace parkbot::records {

namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Opcode : std::uint8_t { Header = 0x01, Footer = 0x02, SchemaOp = 0x03, ChannelOp = 0x04, Message = 0x05,
                             Statistics = 0x0B, DataEnd = 0x0F };

// MCAP is little-endian throughout.
void putU16(std::string& s, std::uint16_t v) { s.append({char(v & 0xFF), char(v >> 8)}); }
void putU32(std::string& s, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        s.push_back(char((v >> (8 * i)) & 0xFF));
}
void putU64(std::string& s, std::uint64_t v)
{
    for (int i = 0; i < 8; ++i)
        s.push_back(char((v >> (8 * i)) & 0xFF));
}
void putString(std::string& s, const std::string& v)
{
    putU32(s, static_cast<std::uint32_t>(v.size()));
    s += v;
}

} // namespace

McapWriter::McapWriter(const std::string& path, const std::string& profile, const std::string& library)
    : path_(path)
    , out_(path, std::ios::binary | std::ios::trunc)
{
    if (!out_)
        throw Error("mcap '" + path + "': cannot be created");
    out_.write(kMagic, sizeof kMagic);
    offset_ = sizeof kMagic;
    std::string h;
    putString(h, profile);
    putString(h, library);
    record(Header, h);
}

McapWriter::~McapWriter() = default;

void McapWriter::record(std::uint8_t opcode, const std::string& body)
{
    std::string head;
    head.push_back(char(opcode));
    putU64(head, body.size());
    out_.write(head.data(), static_cast<std::streamsize>(head.size()));
    out_.write(body.data(), static_cast<std::streamsize>(body.size()));
    offset_ += head.size() + body.size();
}

std::string McapWriter::schemaRecord(const Schema& s) const
{
    std::string b;
    putU16(b, s.id);
    putString(b, s.name);
    putString(b, "jsonschema");
    putString(b, s.data); // bytes with a uint32 length, like a string
    return b;
}

std::string McapWriter::channelRecord(const Channel& c) const
{
    std::string b;
    putU16(b, c.id);
    putU16(b, c.schemaId);
    putString(b, c.topic);
    putString(b, "json");
    putU32(b, 0); // metadata: an empty map (its byte length)
    return b;
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& jsonSchema)
{
    const Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, jsonSchema}; // 0 means "no schema"
    schemas_.push_back(s);
    record(SchemaOp, schemaRecord(s));
    return s.id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schemaId, const std::string& topic)
{
    const Channel c{static_cast<std::uint16_t>(channels_.size()), schemaId, topic};
    channels_.push_back(c);
    record(ChannelOp, channelRecord(c));
    counts_[c.id] = 0;
    return c.id;
}

void McapWriter::write(std::uint16_t channelId, std::uint64_t logTime_ns, const std::string& json)
{
    std::string b;
    putU16(b, channelId);
    putU32(b, sequence_[channelId]++);
    putU64(b, logTime_ns);
    putU64(b, logTime_ns);
    b += json;
    record(Message, b);
    ++counts_[channelId];
    firstTime_ = total_ == 0 ? logTime_ns : std::min(firstTime_, logTime_ns);
    lastTime_ = std::max(lastTime_, logTime_ns);
    ++total_;
}

void McapWriter::finish()
{
    if (finished_)
        return;
    finished_ = true;
    std::string end;
    putU32(end, 0); // data section CRC not computed
    record(DataEnd, end);
    const std::uint64_t summaryStart = offset_;
    for (const Schema& s : schemas_)
        record(SchemaOp, schemaRecord(s));
    for (const Channel& c : channels_)
        record(ChannelOp, channelRecord(c));
    std::string st;
    putU64(st, total_);
    putU16(st, static_cast<std::uint16_t>(schemas_.size()));
    putU32(st, static_cast<std::uint32_t>(channels_.size()));
    putU32(st, 0); // attachments
    putU32(st, 0); // metadata
    putU32(st, 0); // chunks
    putU64(st, firstTime_);
    putU64(st, lastTime_);
    std::string counts;
    for (const auto& [id, n] : counts_) {
        putU16(counts, id);
        putU64(counts, n);
    }
    putU32(st, static_cast<std::uint32_t>(counts.size()));
    st += counts;
    record(Statistics, st);
    std::string footer;
    putU64(footer, summaryStart);
    putU64(footer, 0); // no summary offset section
    putU32(footer, 0); // summary CRC not computed
    record(Footer, footer);
    out_.write(kMagic, sizeof kMagic);
    out_.flush();
    if (!out_)
        throw Error("mcap '" + path_ + "': write failed (disk full?)");
}

std::uint64_t McapWriter::messages(std::uint16_t channelId) const
{
    const auto it = counts_.find(channelId);
    return it == counts_.end() ? 0 : it->second;
}

} // namespace parkbot::records
