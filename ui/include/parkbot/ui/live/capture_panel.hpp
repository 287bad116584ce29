#pragma once
// Dataset capture from the station (docs/station.md "Dataset capture"): the operator picks the
// label the robot saves its camera frames under (Off / Trash / No trash) while driving it over
// a labelled area, sees how many frames each label holds in the robot's capture folder, the
// frames dropped and the space left, and why a robot cannot capture (no --capture-dir, a write
// error). The frames stay on the robot (never over the radio); `parkbot evaluate` and the
// dataset tools read its folder afterwards. The buttons show the label the robot reports, not
// the one last clicked: a capture that stopped by itself reads "Off" with the reason beside it.

#include "parkbot/comms/station/capture_controller.hpp"

#include <QFrame>

class QButtonGroup;
class QLabel;
class QPushButton;
class QDoubleSpinBox;
class QSpinBox;

namespace parkbot::ui::live {

class CapturePanel : public QFrame {
    Q_OBJECT
public:
    explicit CapturePanel(QWidget* parent = nullptr);
    /// Buttons and the spin box drive capture; its status and outcomes come back here.
    void attach(comms::station::CaptureController* capture);

    /// "off", "trash", "no-trash".
    QPushButton* labelButton(const QString& key) const;
    QSpinBox* everyBox() const { return every_; }
    /// Seconds between frames kept while the robot stands still (0: every frame).
    QDoubleSpinBox* stillBox() const { return still_; }
    QString stateText() const;
    QString countsText() const;
    QString outcomeText() const;

public slots:
    void setStatus(const parkbot::comms::station::CaptureStatus& status);
    void showOutcome(bool ok, const QString& message);
    /// The robot's own standing-still interval (CaptureController::stillIntervalRead), shown
    /// without being sent back.
    void showRobotStillInterval(bool known, double seconds, const QString& why);

signals:
    /// 0 off, 1 trash, 2 no-trash
    void labelRequested(int label);
    void everyRequested(int every);
    void stillRequested(double seconds);

private:
    QLabel* state_ = nullptr;
    QLabel* counts_ = nullptr;
    QLabel* outcome_ = nullptr;
    QButtonGroup* labels_ = nullptr;
    QSpinBox* every_ = nullptr;
    QDoubleSpinBox* still_ = nullptr;
    comms::station::CaptureStatus shown_; ///< the robot's last report, shown again after a refusal
    /// The last report that was not Unknown: a robot that goes unheard while capturing may well
    /// go on capturing (it saves onboard), so the panel says so instead of "Off".
    comms::station::CaptureStatus lastKnown_;
    bool showing_ = false; ///< setStatus is moving the controls: not the operator's request
};

} // namespace parkbot::ui::live
