#pragma once
// The rows of one trial as the records store keeps them (docs/records.md, schema v3).
// Every stream row carries t_us: microseconds since the UNIX epoch (UTC) on the station's
// clock when the row was received or made, so streams interleave and tlog export is exact.
// Positions are WGS84 degrees; headings degrees clockwise from north; speeds m/s.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace parkbot::records {

using TrialId = std::int64_t;

/// Which way a MAVLink frame went over the link.
enum class Direction : int { FromRobot = 0, ToRobot = 1 };

struct FrameRow {
    std::int64_t t_us = 0;
    Direction direction = Direction::FromRobot;
    std::uint32_t msgid = 0;
    std::uint8_t sysid = 0;
    std::vector<std::uint8_t> bytes; ///< the whole frame as on the wire (header..signature)
};

struct PoseRow {
    std::int64_t t_us = 0;
    double lat_deg = 0, lon_deg = 0;
    double alt_m = 0;
    double heading_deg = 0;                ///< clockwise from north
    double speed_mps = 0;
    std::optional<int> fixType;            ///< GPS_RAW_INT fix_type (6 RTK fixed), when known
    std::optional<double> hAcc_m;          ///< horizontal accuracy, when known
    std::optional<double> crossTrack_m;    ///< latest NAV_CONTROLLER_OUTPUT xtrack_error
};

struct ClassificationRow {
    std::int64_t t_us = 0;
    std::int64_t frameIndex = 0;
    double pTrash = 0;        ///< 0..1
    double movingAverage = 0; ///< 0..1, last 10 decisions
    bool decision = false;    ///< the frame counted as trash
    double lat_deg = 0, lon_deg = 0; ///< patch centre
    int modelId = 0;
};

struct DetectionRow {
    std::int64_t t_us = 0;
    std::int64_t detectionId = 0; ///< the robot's id (PARKBOT_DETECTION.detection_id)
    double lat_deg = 0, lon_deg = 0;
    double confidence = 0;        ///< 0..1
    std::vector<std::uint8_t> thumbnailJpeg; ///< empty when none arrived
};

/// The outcome of a detection's pickup, applied to the detection row with that id.
struct PickupRow {
    std::int64_t t_us = 0;
    std::int64_t detectionId = 0;
    std::string outcome; ///< picked | missed | aborted | too large
    double duration_s = 0;
    double lat_deg = 0, lon_deg = 0;
};

/// A detection's JPEG thumbnail, arrived after the detection (image transfer).
struct ThumbnailRow {
    std::int64_t detectionId = 0;
    std::vector<std::uint8_t> jpeg;
};

/// A command as sent; its outcome comes later as a CommandResultRow with the same key.
struct CommandRow {
    std::int64_t t_us = 0;  ///< first transmission
    int command = 0;        ///< MAV_CMD
    std::string name;       ///< e.g. "arm", "MAV_CMD 400"
    std::string paramsJson; ///< [p1..p7]
    std::string source;     ///< operator | supervisor | link
};

struct CommandResultRow {
    std::int64_t t_us = 0;  ///< when the final ack (or give-up) arrived
    int command = 0;        ///< matched against the latest open command with this number
    int resends = 0;        ///< transmissions after the first
    bool acked = false;
    int result = -1;        ///< MAV_RESULT, -1 none
    double latency_s = 0;   ///< first transmission to final ack
};

struct EventRow {
    std::int64_t t_us = 0;
    std::string kind;  ///< state | status | stage | link | geofence | operator | error | recording
    int severity = 6;  ///< MAV_SEVERITY (0 emergency .. 7 debug), 6 info
    std::string text;
};

struct LinkStatsRow {
    std::int64_t t_us = 0;
    double in_Bps = 0, out_Bps = 0;
    std::int64_t framesIn = 0, framesOut = 0, framesLost = 0, crcErrors = 0;
    double loss = 0;          ///< 0..1
    std::optional<int> rssi;  ///< RADIO_STATUS, when a radio reports
    std::optional<int> remoteRssi;
};

/// What was really there: the simulation's truth, or the operator's count afterwards.
struct GroundTruthRow {
    std::int64_t t_us = 0;
    std::string source; ///< sim | operator
    int itemsTotal = 0, itemsCollected = 0, drivenOver = 0, detected = 0, pickedOfDetected = 0;
    int falseDetections = 0, distractorsPicked = 0;
    double missionDuration_s = 0, positionRms_m = 0, crossTrackRms_m = 0;
    std::optional<double> trueLat_deg, trueLon_deg; ///< the true robot position at t_us (sim)
    std::string notes;
};

/// One item of litter placed or found, optionally on the map (operator-entered truth).
struct GroundTruthItemRow {
    std::string kind; ///< bottle, can, ...
    std::optional<double> lat_deg, lon_deg;
    bool collected = false;
};

/// Rows handed to the store together; written in one transaction.
struct RowBatch {
    TrialId trial = 0;
    std::vector<FrameRow> frames;
    std::vector<PoseRow> poses;
    std::vector<ClassificationRow> classifications;
    std::vector<DetectionRow> detections;
    std::vector<PickupRow> pickups;
    std::vector<ThumbnailRow> thumbnails;
    std::vector<CommandRow> commands;
    std::vector<CommandResultRow> commandResults;
    std::vector<EventRow> events;
    std::vector<LinkStatsRow> linkStats;
    std::vector<GroundTruthRow> groundTruth;
    std::size_t size() const
    {
        return frames.size() + poses.size() + classifications.size() + detections.size() + pickups.size() + thumbnails.size()
               + commands.size() + commandResults.size() + events.size() + linkStats.size() + groundTruth.size();
    }
    bool empty() const { return size() == 0; }
};

/// What the station knows when a trial starts.
struct TrialHeader {
    std::string startedUtc; ///< ISO 8601 UTC
    std::string fieldName;
    std::string fieldGeoJson;
    std::int64_t fieldVersionId = 0; ///< field_versions.id, 0 none
    std::int64_t planId = 0;         ///< plans.id, 0 none
    std::string robotName;           ///< e.g. "sim 1", "rover 3"; empty: unknown robot
    int robotSysid = 0;
    std::string operatorName;
    std::string softwareVersion;
    std::string modelVersion;   ///< the classifier: name and hash, or "colour"
    std::string thresholdsJson; ///< e.g. {"frame_p":0.5,"moving_average":0.9,"window":10}
};

/// Table IV figures of one trial (nested: driven over ⊇ detected ⊇ picked).
struct TableIv {
    int items = 0, drivenOver = 0, detected = 0, pickedOfDetected = 0;
    int removedOutsideChain = 0; ///< removed although not driven over and detected (reported, not in total)
    int falseDetections = 0, distractorsPicked = 0;
    std::optional<double> navigation, detection, pickup, total; ///< nullopt without truth
};

/// Table IV from a ground-truth count (the simulation's at the trial's end, or an operator's):
/// ratios as SimRig's TrialScore computes them (0 for an empty denominator), nullopt when no
/// items were placed.
TableIv tableIvFromTruth(const GroundTruthRow& truth);
/// How a simulation's end-of-trial truth row's notes begin (the live rows during the run say "live").
inline constexpr const char* kEndOfTrialNotes = "end of trial: ";
/// A simulation's truth sent when its trial ended (not one of the live ones during the run).
inline bool isEndOfTrialTruth(const GroundTruthRow& truth)
{
    return truth.source == "sim" && truth.notes.rfind(kEndOfTrialNotes, 0) == 0;
}

struct TrialEnd {
    std::string endedUtc;
    std::string outcome; ///< completed | aborted | e-stopped | failed | interrupted
    std::string error;   ///< why it did not complete; empty when completed
    std::optional<TableIv> figures;
    std::optional<double> duration_s; ///< robot time leaving armed to the end
    std::string summaryJson;          ///< the whole summary as the trial command printed it
};

struct TrialRow {
    TrialId id = 0;
    std::string startedUtc, endedUtc; ///< endedUtc empty while recording
    std::string outcome;              ///< empty while recording
    std::string fieldName, fieldGeoJson, robotName, operatorName;
    std::int64_t fieldVersionId = 0, planId = 0;
    std::string softwareVersion, modelVersion, thresholdsJson, error, notes, summaryJson;
    TableIv figures;
    std::optional<double> duration_s;
};

struct TrialCounts {
    std::int64_t frames = 0, poses = 0, classifications = 0, detections = 0, commands = 0, events = 0;
    std::int64_t linkStats = 0, groundTruth = 0;
};

/// Filters of the trial list (review table); empty / nullopt fields do not filter.
struct TrialFilter {
    std::string fieldName;
    std::string robotName;
    std::string outcome;
    std::string startedFromUtc, startedToUtc; ///< ISO 8601 UTC, inclusive range on started_utc
    int limit = 0;                            ///< 0: all
};

} // namespace parkbot::records
