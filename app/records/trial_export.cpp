#include "parkbot/records/trial_export.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/mcap_writer.hpp"
#include "parkbot/records/utc_time.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

namespace parkbot::records {

namespace {

constexpr std::int64_t kAll_min = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kAll_max = std::numeric_limits<std::int64_t>::max();

void requireTrial(const TrialStore& store, TrialId id)
{
    if (!store.trial(id))
        throw Error("no trial " + std::to_string(id) + " in the records database");
}

/// An export is written beside its destination as PATH.partial and renamed over PATH only when
/// complete, so a failed export (a damaged database, a full disk) leaves no file that looks
/// whole, and an existing PATH stays as it was until the new one is ready.
class PartialFile {
public:
    PartialFile(const TrialStore& store, std::string path)
        : path_(std::move(path))
        , partial_(path_ + ".partial")
    {
        refuseStorageFile(store, path_);
        refuseStorageFile(store, partial_);
    }
    PartialFile(const PartialFile&) = delete;
    PartialFile& operator=(const PartialFile&) = delete;
    ~PartialFile()
    {
        if (!committed_) {
            std::error_code ec;
            std::filesystem::remove(partial_, ec);
        }
    }
    const std::string& path() const { return path_; }
    const std::string& partial() const { return partial_; }
    void commit()
    {
        std::error_code ec;
        std::filesystem::rename(partial_, path_, ec);
        if (ec)
            throw Error("export '" + path_ + "': cannot put the finished file in place: " + ec.message());
        committed_ = true;
    }

private:
    /// The records database must never be the export's destination: writing there would
    /// truncate the very file being read.
    static void refuseStorageFile(const TrialStore& store, const std::string& path)
    {
        std::error_code ec;
        const auto target = std::filesystem::weakly_canonical(path, ec);
        for (const std::string& f : store.storageFiles()) {
            std::error_code ec2;
            const bool same = std::filesystem::exists(f, ec2) && std::filesystem::exists(path, ec2)
                                  ? std::filesystem::equivalent(f, path, ec2)
                                  : !ec && std::filesystem::weakly_canonical(f, ec2) == target;
            if (same)
                throw Error("export '" + path + "': that is the records database's own file (" + f
                            + "); choose another path");
        }
    }

    std::string path_, partial_;
    bool committed_ = false;
};

/// An output stream into a PartialFile; finish() checks the writes and puts the file in place.
class ExportFile {
public:
    ExportFile(const TrialStore& store, const std::string& path)
        : file_(store, path)
        , out_(file_.partial(), std::ios::binary | std::ios::trunc)
    {
        if (!out_)
            throw Error("export '" + path + "': cannot be created");
    }
    std::ofstream& out() { return out_; }
    void finish()
    {
        out_.flush();
        if (!out_)
            throw Error("export '" + file_.path() + "': write failed (disk full?)");
        out_.close();
        file_.commit();
    }

private:
    PartialFile file_;
    std::ofstream out_;
};

std::string num(double v)
{
    if (!std::isfinite(v))
        return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
std::string num(std::int64_t v) { return std::to_string(v); }
template <class T> std::string opt(const std::optional<T>& v) { return v ? num(*v) : ""; }
template <class T> std::string optJson(const std::optional<T>& v) { return v ? num(*v) : "null"; }
std::string seconds(std::int64_t t_us)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6f", double(t_us) * 1e-6);
    return buf;
}
std::string csvText(const std::string& s)
{
    std::string o = "\"";
    for (char c : s)
        o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
}

std::string poseJson(const PoseRow& p)
{
    return "{\"t_us\":" + num(p.t_us) + ",\"lat_deg\":" + num(p.lat_deg) + ",\"lon_deg\":" + num(p.lon_deg)
           + ",\"alt_m\":" + num(p.alt_m) + ",\"heading_deg\":" + num(p.heading_deg) + ",\"speed_mps\":" + num(p.speed_mps)
           + ",\"fix_type\":" + optJson(p.fixType.has_value() ? std::optional<std::int64_t>(*p.fixType) : std::nullopt)
           + ",\"h_acc_m\":" + optJson(p.hAcc_m) + ",\"crosstrack_m\":" + optJson(p.crossTrack_m) + "}";
}

} // namespace

std::string jsonString(const std::string& text)
{
    std::string o = "\"";
    for (unsigned char c : text) {
        switch (c) {
        case '"': o += "\\\""; break;
        case '\\': o += "\\\\"; break;
        case '\n': o += "\\n"; break;
        case '\r': o += "\\r"; break;
        case '\t': o += "\\t"; break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                o += buf;
            } else {
                o.push_back(static_cast<char>(c));
            }
        }
    }
    return o + "\"";
}

ExportCounts exportTlog(const TrialStore& store, TrialId id, const std::string& path)
{
    requireTrial(store, id);
    ExportFile file(store, path);
    std::ofstream& out = file.out();
    std::int64_t n = 0;
    store.forEachFrame(id, [&](const FrameRow& f) {
        char ts[8];
        const auto t = static_cast<std::uint64_t>(f.t_us);
        for (int i = 0; i < 8; ++i)
            ts[i] = static_cast<char>((t >> (8 * (7 - i))) & 0xFF);
        out.write(ts, 8);
        out.write(reinterpret_cast<const char*>(f.bytes.data()), static_cast<std::streamsize>(f.bytes.size()));
        ++n;
    });
    file.finish();
    return {{{"frames", n}}, {path}};
}

ExportCounts exportCsv(const TrialStore& store, TrialId id, const std::string& folder)
{
    requireTrial(store, id);
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
        throw Error("export '" + folder + "': cannot create the folder: " + ec.message());
    ExportCounts c;
    const auto file = [&](const std::string& name, const std::string& header, auto&& body) {
        const std::string path = (std::filesystem::path(folder) / (name + ".csv")).string();
        ExportFile f(store, path);
        f.out() << header << '\n';
        c.rows[name] = body(f.out());
        f.finish();
        c.files.push_back(path);
    };
    file("poses", "t_s,lat_deg,lon_deg,alt_m,heading_deg,speed_mps,fix_type,h_acc_m,crosstrack_m", [&](std::ofstream& o) {
        std::int64_t n = 0;
        for (const PoseRow& p : store.poses(id, kAll_min, kAll_max)) {
            o << seconds(p.t_us) << ',' << num(p.lat_deg) << ',' << num(p.lon_deg) << ',' << num(p.alt_m) << ','
              << num(p.heading_deg) << ',' << num(p.speed_mps) << ','
              << (p.fixType ? std::to_string(*p.fixType) : std::string()) << ',' << opt(p.hAcc_m) << ','
              << opt(p.crossTrack_m) << '\n';
            ++n;
        }
        return n;
    });
    file("classifications", "t_s,frame_index,p_trash,moving_average,decision,lat_deg,lon_deg,model_id", [&](std::ofstream& o) {
        std::int64_t n = 0;
        for (const ClassificationRow& r : store.classifications(id, kAll_min, kAll_max)) {
            o << seconds(r.t_us) << ',' << r.frameIndex << ',' << num(r.pTrash) << ',' << num(r.movingAverage) << ','
              << (r.decision ? 1 : 0) << ',' << num(r.lat_deg) << ',' << num(r.lon_deg) << ',' << r.modelId << '\n';
            ++n;
        }
        return n;
    });
    file("detections", "t_s,detection_id,lat_deg,lon_deg,confidence,outcome,pickup_t_s,has_thumbnail", [&](std::ofstream& o) {
        std::int64_t n = 0;
        for (const auto& d : store.detections(id)) {
            o << seconds(d.row.t_us) << ',' << d.row.detectionId << ',' << num(d.row.lat_deg) << ',' << num(d.row.lon_deg)
              << ',' << num(d.row.confidence) << ',' << csvText(d.outcome) << ','
              << (d.pickup_t_us ? seconds(*d.pickup_t_us) : std::string()) << ',' << (d.hasThumbnail ? 1 : 0) << '\n';
            ++n;
        }
        return n;
    });
    file("commands", "t_s,command,name,params,source,resends,acked,result,latency_s", [&](std::ofstream& o) {
        std::int64_t n = 0;
        for (const auto& cmd : store.commands(id)) {
            o << seconds(cmd.row.t_us) << ',' << cmd.row.command << ',' << csvText(cmd.row.name) << ','
              << csvText(cmd.row.paramsJson) << ',' << csvText(cmd.row.source) << ','
              << (cmd.result ? std::to_string(cmd.result->resends) : std::string()) << ','
              << (cmd.result ? (cmd.result->acked ? "1" : "0") : "") << ','
              << (cmd.result && cmd.result->result >= 0 ? std::to_string(cmd.result->result) : std::string()) << ','
              << (cmd.result ? num(cmd.result->latency_s) : std::string()) << '\n';
            ++n;
        }
        return n;
    });
    file("events", "t_s,kind,severity,text", [&](std::ofstream& o) {
        std::int64_t n = 0;
        for (const EventRow& e : store.events(id, kAll_min, kAll_max)) {
            o << seconds(e.t_us) << ',' << csvText(e.kind) << ',' << e.severity << ',' << csvText(e.text) << '\n';
            ++n;
        }
        return n;
    });
    file("link_stats", "t_s,in_Bps,out_Bps,frames_in,frames_out,frames_lost,crc_errors,loss,rssi,remote_rssi",
         [&](std::ofstream& o) {
             std::int64_t n = 0;
             for (const LinkStatsRow& l : store.linkStats(id, kAll_min, kAll_max)) {
                 o << seconds(l.t_us) << ',' << num(l.in_Bps) << ',' << num(l.out_Bps) << ',' << l.framesIn << ','
                   << l.framesOut << ',' << l.framesLost << ',' << l.crcErrors << ',' << num(l.loss) << ','
                   << (l.rssi ? std::to_string(*l.rssi) : std::string()) << ','
                   << (l.remoteRssi ? std::to_string(*l.remoteRssi) : std::string()) << '\n';
                 ++n;
             }
             return n;
         });
    file("ground_truth",
         "t_s,source,items_total,items_collected,driven_over,detected,picked_of_detected,false_detections,"
         "distractors_picked,mission_s,position_rms_m,crosstrack_rms_m,true_lat_deg,true_lon_deg,notes",
         [&](std::ofstream& o) {
             std::int64_t n = 0;
             for (const GroundTruthRow& g : store.groundTruth(id)) {
                 o << seconds(g.t_us) << ',' << csvText(g.source) << ',' << g.itemsTotal << ',' << g.itemsCollected << ','
                   << g.drivenOver << ',' << g.detected << ',' << g.pickedOfDetected << ',' << g.falseDetections << ','
                   << g.distractorsPicked << ',' << num(g.missionDuration_s) << ',' << num(g.positionRms_m) << ','
                   << num(g.crossTrackRms_m) << ',' << opt(g.trueLat_deg) << ',' << opt(g.trueLon_deg) << ','
                   << csvText(g.notes) << '\n';
                 ++n;
             }
             return n;
         });
    return c;
}

ExportCounts exportGeoJson(const TrialStore& store, TrialId id, const std::string& path)
{
    const auto trial = store.trial(id);
    if (!trial)
        throw Error("no trial " + std::to_string(id) + " in the records database");
    const auto poses = store.poses(id, kAll_min, kAll_max);
    const auto detections = store.detections(id);
    ExportFile file(store, path);
    std::ofstream& out = file.out();
    out << "{\"type\":\"FeatureCollection\",\"features\":[";
    out << "{\"type\":\"Feature\",\"properties\":{\"kind\":\"track\",\"trial_id\":" << id
        << ",\"field\":" << jsonString(trial->fieldName) << ",\"poses\":" << poses.size() << ",\"started_utc\":"
        << jsonString(trial->startedUtc) << "},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[";
    for (std::size_t i = 0; i < poses.size(); ++i)
        out << (i ? "," : "") << '[' << num(poses[i].lon_deg) << ',' << num(poses[i].lat_deg) << ']';
    out << "]}}";
    std::int64_t pickups = 0;
    for (const auto& d : detections) {
        out << ",{\"type\":\"Feature\",\"properties\":{\"kind\":\"detection\",\"detection_id\":" << d.row.detectionId
            << ",\"t_utc\":" << jsonString(isoUtcFromMicros(d.row.t_us)) << ",\"confidence\":" << num(d.row.confidence)
            << ",\"outcome\":" << (d.outcome.empty() ? "null" : jsonString(d.outcome))
            << "},\"geometry\":{\"type\":\"Point\",\"coordinates\":[" << num(d.row.lon_deg) << ',' << num(d.row.lat_deg)
            << "]}}";
        if (d.pickup_t_us) {
            ++pickups;
            out << ",{\"type\":\"Feature\",\"properties\":{\"kind\":\"pickup\",\"detection_id\":" << d.row.detectionId
                << ",\"t_utc\":" << jsonString(isoUtcFromMicros(*d.pickup_t_us)) << ",\"outcome\":" << jsonString(d.outcome)
                << "},\"geometry\":{\"type\":\"Point\",\"coordinates\":[" << num(d.row.lon_deg) << ','
                << num(d.row.lat_deg) << "]}}";
        }
    }
    out << "]}\n";
    file.finish();
    return {{{"track_points", std::int64_t(poses.size())},
             {"detections", std::int64_t(detections.size())},
             {"pickups", pickups}},
            {path}};
}

namespace {
/// The MCAP export's channels and messages, written to path; the file is closed on return.
ExportCounts writeMcap(const TrialStore& store, TrialId id, const std::string& path)
{
    McapWriter w(path, "", "parkbot records");
    const auto object = [](const std::string& props) { return "{\"type\":\"object\",\"properties\":{" + props + "}}"; };
    const std::uint16_t poseSchema = w.addSchema(
        "parkbot.Pose", object("\"t_us\":{\"type\":\"integer\"},\"lat_deg\":{\"type\":\"number\"},\"lon_deg\":{\"type\":"
                               "\"number\"},\"heading_deg\":{\"type\":\"number\"},\"speed_mps\":{\"type\":\"number\"}"));
    const std::uint16_t classSchema = w.addSchema(
        "parkbot.Classification",
        object("\"t_us\":{\"type\":\"integer\"},\"p_trash\":{\"type\":\"number\"},\"moving_average\":{\"type\":\"number\"}"));
    const std::uint16_t detSchema = w.addSchema(
        "parkbot.Detection", object("\"t_us\":{\"type\":\"integer\"},\"detection_id\":{\"type\":\"integer\"},\"confidence\":"
                                    "{\"type\":\"number\"},\"outcome\":{\"type\":[\"string\",\"null\"]}"));
    const std::uint16_t eventSchema = w.addSchema(
        "parkbot.Event", object("\"t_us\":{\"type\":\"integer\"},\"kind\":{\"type\":\"string\"},\"text\":{\"type\":\"string\"}"));
    const std::uint16_t pose = w.addChannel(poseSchema, "/pose");
    const std::uint16_t cls = w.addChannel(classSchema, "/classification");
    const std::uint16_t det = w.addChannel(detSchema, "/detection");
    const std::uint16_t ev = w.addChannel(eventSchema, "/event");
    const auto ns = [](std::int64_t t_us) { return static_cast<std::uint64_t>(t_us) * 1000u; };
    // Messages in log-time order per channel; readers sort by log time across channels.
    for (const PoseRow& p : store.poses(id, kAll_min, kAll_max))
        w.write(pose, ns(p.t_us), poseJson(p));
    for (const ClassificationRow& c : store.classifications(id, kAll_min, kAll_max))
        w.write(cls, ns(c.t_us),
                "{\"t_us\":" + num(c.t_us) + ",\"frame_index\":" + num(c.frameIndex) + ",\"p_trash\":" + num(c.pTrash)
                    + ",\"moving_average\":" + num(c.movingAverage) + ",\"decision\":" + (c.decision ? "true" : "false")
                    + ",\"lat_deg\":" + num(c.lat_deg) + ",\"lon_deg\":" + num(c.lon_deg) + "}");
    for (const auto& d : store.detections(id))
        w.write(det, ns(d.row.t_us),
                "{\"t_us\":" + num(d.row.t_us) + ",\"detection_id\":" + num(d.row.detectionId) + ",\"lat_deg\":"
                    + num(d.row.lat_deg) + ",\"lon_deg\":" + num(d.row.lon_deg) + ",\"confidence\":" + num(d.row.confidence)
                    + ",\"outcome\":" + (d.outcome.empty() ? std::string("null") : jsonString(d.outcome)) + "}");
    for (const EventRow& e : store.events(id, kAll_min, kAll_max))
        w.write(ev, ns(e.t_us),
                "{\"t_us\":" + num(e.t_us) + ",\"kind\":" + jsonString(e.kind) + ",\"severity\":" + num(std::int64_t(e.severity))
                    + ",\"text\":" + jsonString(e.text) + "}");
    w.finish();
    return {{{"pose", std::int64_t(w.messages(pose))},
             {"classification", std::int64_t(w.messages(cls))},
             {"detection", std::int64_t(w.messages(det))},
             {"event", std::int64_t(w.messages(ev))}},
            {}};
}
} // namespace

ExportCounts exportMcap(const TrialStore& store, TrialId id, const std::string& path)
{
    requireTrial(store, id);
    PartialFile file(store, path);
    ExportCounts counts = writeMcap(store, id, file.partial()); // closed before it is renamed
    file.commit();
    counts.files = {path};
    return counts;
}

} // namespace parkbot::records
