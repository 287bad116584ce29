#pragma once
// Mission protocol, ground side (the station): uploads a mission/fence/rally list to a
// vehicle and downloads one from it. Upload: MISSION_COUNT, then answer each
// MISSION_REQUEST_INT with the item until MISSION_ACK; download: MISSION_REQUEST_LIST, then
// request each item, then MISSION_ACK. Every wait has a timeout after which the last message
// is sent again; maxRetries timeouts in a row without progress end the transfer with an
// error. One transfer at a time; each ends with exactly one result.
//
// Timeouts (tuned, see mission_server.hpp): QGroundControl's 1500 ms ack / 250 ms item /
// 5 retries lose 100-item uploads at 30% loss; here 500 ms / 250 ms / 20.

#include "parkbot/comms/mavlink/frame.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/mission_items.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>

class QTimer;

namespace parkbot::comms::link {
class MavlinkLink;
}

namespace parkbot::comms::vehicle {

struct MissionTransferResult {
    bool ok = false;
    bool upload = true;
    MissionType type = MissionType::Mission;
    MissionResult result = MissionResult::Error; ///< the vehicle's answer when it gave one
    QString error;                               ///< empty when ok
    std::vector<MissionItem> items;              ///< downloaded items
    int resends = 0;                             ///< messages sent again after a timeout
    double elapsed_s = 0;
};

class MissionClient : public QObject {
    Q_OBJECT
public:
    struct Options {
        int ackTimeout_ms = 500;  ///< waiting for the first request / the count
        int itemTimeout_ms = 250; ///< waiting for the final ack / an item
        int maxRetries = 20;      ///< timeouts in a row
    };
    using Callback = std::function<void(const MissionTransferResult&)>;

    MissionClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, Options options,
                  QObject* parent = nullptr);
    MissionClient(link::MavlinkLink& link, std::uint8_t targetSystem, std::uint8_t targetComponent, QObject* parent = nullptr)
        : MissionClient(link, targetSystem, targetComponent, Options{}, parent)
    {
    }

    /// Starts an upload; false (and done called with an error) when a transfer is running.
    bool upload(MissionType type, std::vector<MissionItem> items, Callback done = {});
    bool download(MissionType type, Callback done = {});
    bool busy() const { return phase_ != Phase::Idle; }

signals:
    void progress(int done, int total);
    void finished(const parkbot::comms::vehicle::MissionTransferResult& result);

private:
    enum class Phase { Idle, SendingCount, SendingItems, WaitingList, ReceivingItems };
    void onFrame(const mavlink::Frame& frame);
    void tick();
    void resend();
    void sendItem(std::uint16_t seq);
    void requestItem(std::uint16_t seq);
    void sendList();
    void sendCount();
    void finish(bool ok, MissionResult result, QString error);
    bool refuseBusy(bool upload, MissionType type, const Callback& done);

    link::MavlinkLink& link_;
    std::uint8_t targetSystem_, targetComponent_;
    Options options_;
    QTimer* ticker_ = nullptr;
    Phase phase_ = Phase::Idle;
    MissionTransferResult result_;
    Callback done_;
    std::vector<MissionItem> items_;
    int count_ = 0;          ///< items in the transfer
    int lastSent_ = -1;      ///< upload: last item sent
    bool sentLast_ = false;  ///< upload: the final item went out at least once
    int retries_ = 0;
    QElapsedTimer activity_; ///< last message that made progress (or last resend)
    QElapsedTimer since_;
};

} // namespace parkbot::comms::vehicle
