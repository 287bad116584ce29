#include "parkbot/records/mavlink/tlog_import.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/tlog.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/records/mavlink/frame_row_decoder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <chrono>
#include <filesystem>
#include <set>

namespace parkbot::records::mavlink_rows {

namespace {
constexpr std::uint8_t kTypeGcs = 6;
constexpr std::size_t kBatchRows = 20000;
/// A tlog's time stamps are UNIX microseconds of the recording: from 2000 to a day from now.
/// Outside that range a "record" is random bytes that happened to frame (a file that is not a
/// tlog, or a damaged stretch of one).
constexpr std::uint64_t kEarliest_us = 946684800ull * 1000000ull; // 2000-01-01T00:00:00Z
bool plausibleTime(std::uint64_t t_us)
{
    const auto now_us = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
    return t_us >= kEarliest_us && t_us <= now_us + 86400ull * 1000000ull;
}
} // namespace

TlogImport importTlog(TrialStore& store, const std::string& path, const std::string& softwareVersion)
{
    comms::mavlink::TlogContents log = comms::mavlink::readTlog(path);
    const std::size_t framed = log.records.size();
    std::erase_if(log.records, [](const comms::mavlink::TlogRecord& r) { return !plausibleTime(r.unixTime_us); });
    const std::size_t badTime = framed - log.records.size();
    if (log.records.empty())
        throw Error("tlog '" + path + "': no MAVLink frame in it ("
                    + (badTime ? std::to_string(badTime) + " framed records with time stamps outside 2000..now, " : std::string())
                    + std::to_string(log.stats.bytesDiscarded) + " bytes skipped)");
    // More damaged records than good ones: random bytes framing by chance, not a damaged log.
    if (log.stats.crcErrors + badTime > log.records.size())
        throw Error("tlog '" + path + "': " + std::to_string(log.records.size()) + " good records against "
                    + std::to_string(log.stats.crcErrors) + " with a bad checksum and " + std::to_string(badTime)
                    + " with an impossible time stamp: not a tlog, or too damaged to import");
    // Ground stations: systems whose heartbeat says MAV_TYPE_GCS, or ids 250..255 by convention.
    std::set<std::uint8_t> stations;
    for (const auto& r : log.records)
        if (auto hb = comms::mavlink::decode<comms::mavlink::msg::Heartbeat>(r.parsed.frame); hb && hb->type == kTypeGcs)
            stations.insert(r.parsed.frame.sysid);
    const auto fromStation = [&](std::uint8_t sysid) { return stations.count(sysid) || sysid >= 250; };

    TrialHeader h;
    h.startedUtc = isoUtcFromMicros(static_cast<std::int64_t>(log.records.front().unixTime_us));
    h.fieldName = "imported: " + std::filesystem::path(path).filename().string();
    h.fieldGeoJson = "{}";
    h.softwareVersion = softwareVersion;
    for (const auto& r : log.records)
        if (!fromStation(r.parsed.frame.sysid)) {
            h.robotName = "tlog robot " + std::to_string(r.parsed.frame.sysid);
            h.robotSysid = r.parsed.frame.sysid;
            break;
        }
    TlogImport result;
    result.trialId = store.beginTrial(h);
    result.crcErrors = static_cast<std::int64_t>(log.stats.crcErrors);
    result.implausibleTimes = static_cast<std::int64_t>(badTime);
    result.bytesSkipped = static_cast<std::int64_t>(log.stats.bytesDiscarded);
    FrameRowDecoder decoder;
    RowBatch batch;
    batch.trial = result.trialId;
    const auto flush = [&] {
        result.frames += static_cast<std::int64_t>(batch.frames.size());
        result.poses += static_cast<std::int64_t>(batch.poses.size());
        result.events += static_cast<std::int64_t>(batch.events.size());
        store.append(batch);
        batch = RowBatch{};
        batch.trial = result.trialId;
    };
    try {
        for (const auto& r : log.records) {
            const Direction dir = fromStation(r.parsed.frame.sysid) ? Direction::ToRobot : Direction::FromRobot;
            decoder.decode(r.parsed.frame, dir, static_cast<std::int64_t>(r.unixTime_us), batch);
            if (batch.size() >= kBatchRows)
                flush();
        }
        flush();
        TrialEnd end;
        end.endedUtc = isoUtcFromMicros(static_cast<std::int64_t>(log.records.back().unixTime_us));
        end.outcome = "completed";
        end.summaryJson = "{\"imported_from\":" + std::string("\"") + std::filesystem::path(path).filename().string()
                          + "\",\"frames\":" + std::to_string(result.frames) + "}";
        store.endTrial(result.trialId, end);
        store.setNote(result.trialId, "imported from " + path);
    } catch (...) {
        store.deleteTrial(result.trialId); // no half-imported trial stays behind
        throw;
    }
    return result;
}

} // namespace parkbot::records::mavlink_rows
