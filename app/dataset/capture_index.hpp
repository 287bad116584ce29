#pragma once
// DIR/capture.csv, the index of a dataset capture folder (written by the robot's FrameCapture,
// read by `parkbot dataset split`), one row per saved camera frame:
//   file,label,utc,robot_time_s,lat_deg,lon_deg,east_m,north_m,heading_deg,fix,luma_mean,dark_share
// file is relative to DIR (trash/... or no-trash/...); utc ISO 8601 with milliseconds and Z;
// east/north metres in the field's local ENU frame; heading degrees counter-clockwise from east;
// luma_mean 0..255 and dark_share (pixels with luma under kCaptureDarkLuma) say how it was lit.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace parkbot::dataset {

inline constexpr const char* kCaptureIndexName = "capture.csv";
inline constexpr const char* kCaptureIndexHeader =
    "file,label,utc,robot_time_s,lat_deg,lon_deg,east_m,north_m,heading_deg,fix,luma_mean,dark_share";
inline constexpr int kCaptureDarkLuma = 60;

struct CaptureRow {
    std::string file, label; ///< label: "trash" or "no-trash"
    std::int64_t utc_ms = 0;  ///< UNIX time, ms
    double robotTime_s = 0, lat_deg = 0, lon_deg = 0, east_m = 0, north_m = 0, heading_deg = 0;
    std::string fix;
    double lumaMean = 0, darkShare = 0;
};

/// The row as written (with '\n').
std::string formatCaptureRow(const CaptureRow& row);
/// "2026-12-17T22:48:37.690Z"
std::string formatUtc(std::int64_t utc_ms);

/// Reads DIR/capture.csv. Throws parkbot::Error naming DIR/capture.csv:LINE for a header that is
/// not this format's, a row without 12 fields, an unknown label or a field that is not a number
/// where one is expected. A missing index is an error naming it unless missingIsEmpty.
std::vector<CaptureRow> readCaptureIndex(const std::filesystem::path& dir, bool missingIsEmpty = false);

} // namespace parkbot::dataset
