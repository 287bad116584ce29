#pragma once
// Mission protocol, vehicle side (the robot): receives uploads (MISSION_COUNT, then it
// requests each MISSION_ITEM_INT with MISSION_REQUEST_INT and re-requests after
// itemTimeout_ms) and serves downloads (MISSION_REQUEST_LIST / MISSION_REQUEST_INT), for
// each mission type (mission, fence, rally). An upload is collected in a staging list and
// replaces the current one only when every item arrived and the validator accepts it: an
// interrupted, cancelled or invalid upload leaves the current mission untouched.
//
// Tuning: QGroundControl waits 250 ms per item with 5 retries, which a 100-item upload at
// 30% loss each way does not survive (an item exchange fails with p = 1 - 0.7^2 = 0.51, so
// 6 failures in a row happen to ~1.8% of items). 20 retries: 0.51^21 = 7e-7 per item.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/mission_items.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

class MissionServer : public QObject {
    Q_OBJECT
public:
    struct Options {
        int itemTimeout_ms = 250;     ///< re-request an item after this long
        int maxItemRetries = 20;      ///< consecutive re-requests before the upload is cancelled
        int completedMemory_ms = 5000; ///< how long a finished upload's final ack is repeated
        std::size_t maxItems = 20000;
    };
    /// Returns an error text to refuse a complete upload (answered MAV_MISSION_INVALID).
    using Validator = std::function<std::optional<std::string>(MissionType, const std::vector<MissionItem>&)>;

    MissionServer(link::MavlinkLink& link, Options options, QObject* parent = nullptr);
    explicit MissionServer(link::MavlinkLink& link, QObject* parent = nullptr) : MissionServer(link, Options{}, parent) {}

    void setValidator(Validator v) { validator_ = std::move(v); }
    const std::vector<MissionItem>& current(MissionType type) const;
    void setCurrent(MissionType type, std::vector<MissionItem> items);
    bool uploadInProgress() const { return upload_.active; }

signals:
    void missionReplaced(parkbot::comms::vehicle::MissionType type, int count);
    void uploadFailed(parkbot::comms::vehicle::MissionType type, const QString& reason);

private:
    struct Source {
        std::uint8_t sysid = 0, compid = 0;
        bool operator==(const Source&) const = default;
    };
    struct Upload {
        bool active = false;
        Source from;
        MissionType type = MissionType::Mission;
        std::uint16_t count = 0;
        std::uint16_t next = 0;
        int retries = 0;
        std::vector<MissionItem> staging;
        std::set<std::uint8_t> countSeqs; ///< frame seqs of the COUNTs that started/resent it
        QElapsedTimer lastRequest;
    };
    struct Completed {
        bool valid = false;
        Source from;
        MissionType type = MissionType::Mission;
        std::uint16_t count = 0;
        std::set<std::uint8_t> countSeqs;
        MissionResult result = MissionResult::Accepted;
        QElapsedTimer when;
    };
    void onFrame(const mavlink::Frame& frame);
    void onCount(const mavlink::msg::MissionCount& m, Source from, std::uint8_t frameSeq);
    void onItem(const mavlink::msg::MissionItemInt& m, Source from);
    void tick();
    void request(std::uint16_t seq);
    void finishUpload();
    void ack(Source to, MissionType type, MissionResult result);
    bool completedMatches(Source from, MissionType type, std::uint16_t count) const;

    link::MavlinkLink& link_;
    Options options_;
    Validator validator_;
    QTimer* ticker_ = nullptr;
    Upload upload_;
    Completed completed_;
    std::map<MissionType, std::vector<MissionItem>> current_;
};

} // namespace parkbot::comms::vehicle
