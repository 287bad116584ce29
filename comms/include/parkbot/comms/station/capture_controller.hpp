#pragma once
// The station's side of dataset capture (docs/protocol.md "Dataset capture"): sets the robot's
// CAP_LABEL / CAP_EVERY / CAP_STILL_S parameters (each checked against the value the robot kept:
// a robot without --capture-dir keeps 0, and the operator is told why) and follows its
// PARKBOT_CAPTURE_STATUS. Used by the station GUI's capture panel and `parkbot dataset capture`.
// One request at a time; a newer one waits, replacing one of the same parameter still waiting.

#include "parkbot/comms/mavlink/frame.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <optional>
#include <vector>

namespace parkbot::comms::link {
class MavlinkLink;
}
namespace parkbot::comms::vehicle {
class ParamClient;
struct ParamResult;
class VehicleSession;
} // namespace parkbot::comms::vehicle

namespace parkbot::comms::station {

struct CaptureStatus {
    enum State { Unknown = -1, NotEnabled = 0, Ready = 1, Capturing = 2, Failed = 3 };
    int state = Unknown;  ///< Unknown: no status from the robot in the last kStale_ms
    int label = 0;        ///< 0 off, 1 trash, 2 no-trash
    quint32 trash = 0, noTrash = 0, dropped = 0;
    qint64 free_mb = -1;  ///< -1 unknown
    int every = 0;
};

/// "off", "trash", "no-trash" (the robot's folder names).
QString captureLabelName(int label);

class CaptureController : public QObject {
    Q_OBJECT
public:
    static constexpr int kStale_ms = 3000; ///< three missed 1 Hz reports

    explicit CaptureController(QObject* parent = nullptr);
    ~CaptureController() override;

    /// The active robot (nullptr: none); its capture status starts unknown.
    void setVehicle(link::MavlinkLink* link, vehicle::VehicleSession* vehicle);
    /// label 0 off, 1 trash, 2 no-trash; the outcome comes as requestFinished.
    void setLabel(int label);
    /// One frame saved in `every` (1..100).
    void setEvery(int every);
    /// While the camera's patch stands still, one frame saved in this many seconds (0..600;
    /// 0: every frame). Sent again to each robot that becomes active (its status does not carry
    /// it, and a restarted robot starts at its default). Until it is set, each robot made
    /// active is asked for its own value (stillIntervalRead).
    void setStillInterval(double seconds);
    const CaptureStatus& status() const { return status_; }
    bool busy() const { return inFlight_; }

signals:
    void statusChanged(const parkbot::comms::station::CaptureStatus& status);
    /// ok false: message says what the robot did (kept the old value, did not answer, none active).
    void requestFinished(bool ok, const QString& message);
    /// The active robot's CAP_STILL_S as read from it (known false: it did not answer, e.g. a
    /// robot whose software has no such parameter; why says so). Not sent once the operator
    /// has chosen a value, which the robot is then given instead.
    void stillIntervalRead(bool known, double seconds, const QString& why);
    /// The robot's own words on capture (its STATUSTEXTs that start with "capture"), e.g. why it stopped.
    void robotSaid(const QString& text);

private:
    struct Request {
        std::string name;
        float value;
        std::uint8_t type;
        bool read = false; ///< ask for the value instead of setting it
    };
    void finishRead(const Request& r, const vehicle::ParamResult& result);
    void onFrame(const mavlink::Frame& frame);
    void send(Request r);
    void next();
    void markStale();

    QPointer<link::MavlinkLink> link_;
    QPointer<vehicle::VehicleSession> vehicle_;
    vehicle::ParamClient* params_ = nullptr;
    std::vector<Request> waiting_; ///< in order, one per parameter
    std::optional<double> still_s_; ///< the last setStillInterval
    bool inFlight_ = false;
    bool inFlightRead_ = false; ///< the request in flight is the automatic CAP_STILL_S read
    static constexpr int kReadRetries = 2;
    CaptureStatus status_;
    QTimer stale_;
};

} // namespace parkbot::comms::station
