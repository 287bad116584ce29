#pragma once
// Manual drive with the arrow keys: while enabled, Up/Down drive forward/back and Left/Right turn,
// sent as MANUAL_CONTROL at 10 Hz (comms::vehicle::ManualControlSender) while a key is held;
// the axes go to zero the moment the keys are released, the widget loses focus or the window is
// deactivated. Auto-repeat key events are ignored (the sender repeats by itself). The robot
// obeys only while armed and not running (or paused), and stops by itself 0.5 s after the last
// frame (docs/protocol.md).

#include <QObject>
#include <QPointer>

#include <memory>
#include <set>

namespace parkbot::comms::link {
class MavlinkLink;
}
namespace parkbot::comms::vehicle {
class ManualControlSender;
}

namespace parkbot::ui::live {

class ManualDriveController : public QObject {
    Q_OBJECT
public:
    /// target: the widget whose key events drive (an event filter is installed on it).
    explicit ManualDriveController(QWidget* target, QObject* parent = nullptr);
    ~ManualDriveController() override;

    /// The robot to drive (nullptr: none); any drive in progress stops.
    void setVehicle(comms::link::MavlinkLink* link, int sysid);
    comms::vehicle::ManualControlSender* sender() const { return sender_.get(); }
    bool isEnabled() const { return enabled_; }
    double forward() const { return forward_; }
    double turnRight() const { return turn_; }

public slots:
    void setEnabled(bool enabled);
    /// Zero at once (also called on focus loss).
    void release();

signals:
    /// The axes changed (-1..1 each): for an on-screen indicator.
    void axesChanged(double forward, double turnRight);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void apply();
    QPointer<QWidget> target_;
    std::unique_ptr<comms::vehicle::ManualControlSender> sender_;
    std::set<int> held_;
    bool enabled_ = false;
    double forward_ = 0, turn_ = 0;
};

} // namespace parkbot::ui::live
