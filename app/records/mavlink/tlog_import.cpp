#include "parkbot/records/mavlink/tlog_import.hpp"

#include "parkbot/comms/mavlink/messages_common.hpp"
#include "parkbot/comms/mavlink/tlog.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/records/mavlink/frame_row_decoder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <filesystem>
#include <set>

namespace parkbot::records::mavlink_rows {

namespace {
constexpr std::uint8_t kTypeGcs = 6;
constexpr std::size_t kBatchRows = 20000;
}

TlogImport importTlog(TrialStore& store, const std::string& path, const std::string& softwareVersion)
{
    const comms::mavlink::TlogContents log = comms::mavlink::readTlog(path);
    if (log.records.empty())
        throw Error("tlog '" + path + "': no MAVLink frame in it (" + std::to_string(log.stats.bytesDiscarded)
                    + " bytes skipped)");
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
