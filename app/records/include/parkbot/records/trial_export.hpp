#pragma once
// Exports of one recorded trial (`parkbot trials export`, the review GUI):
//  - tlog: QGroundControl's format, each frame (both directions) after its 8-byte big-endian
//    microsecond UNIX timestamp, in time order;
//  - csv: a folder with one file per table (poses.csv, classifications.csv, ...), time first
//    (t_s: seconds since the UNIX epoch, what PlotJuggler takes as its time axis);
//  - geojson: a FeatureCollection: the track as a LineString, detections and pickups as Points;
//  - mcap: JSON channels /pose, /classification, /detection, /event (Foxglove, Lichtblick).
// Each throws parkbot::Error naming the file when it cannot write it or there is no such trial.
// Each file is written as PATH.partial and renamed over PATH once complete (a failed export
// leaves nothing that looks whole); a PATH that is one of the store's own files is refused.

#include "parkbot/records/trial_store.hpp"

#include <map>
#include <string>

namespace parkbot::records {

struct ExportCounts {
    std::map<std::string, std::int64_t> rows; ///< per table or channel
    std::vector<std::string> files;
};

ExportCounts exportTlog(const TrialStore& store, TrialId id, const std::string& path);
ExportCounts exportCsv(const TrialStore& store, TrialId id, const std::string& folder);
ExportCounts exportGeoJson(const TrialStore& store, TrialId id, const std::string& path);
ExportCounts exportMcap(const TrialStore& store, TrialId id, const std::string& path);

/// A JSON string literal (quotes, escapes) for text.
std::string jsonString(const std::string& text);

} // namespace parkbot::records
