#pragma once
// The RTK panel (a dock): NTRIP caster host/port, credentials, the mountpoint browser from the
// caster's source table, GGA sending with the robot's position, the per-message table, the RTCM
// bytes/s relayed to the robot, and the debounced "corrections stopped" alarm (a banner with
// words and a warning sign, not colour alone). All network work is the RtkCorrectionsSession's
// (comms/gnss); the panel calls it and shows what it says. The owner keeps the session and
// wires session.corrections() to the robot's RtcmSender::send.

#include "parkbot/comms/gnss/rtk_corrections_session.hpp"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableView;
class QTreeWidget;

namespace parkbot::ui::rtk {

class RtcmMessageTableModel;

class RtkPanel : public QWidget {
    Q_OBJECT
public:
    explicit RtkPanel(gnss::RtkCorrectionsSession& session, QWidget* parent = nullptr);

    /// The form as session settings (alarm timings from setAlarmOptions).
    gnss::RtkCorrectionsSession::Settings settings() const;
    /// Fills the form (e.g. from the remembered settings); the password too.
    void setSettings(const gnss::RtkCorrectionsSession::Settings& s);
    /// Raise after / clear after for the alarm (default 5 s / 10 s).
    void setAlarmOptions(const gnss::CorrectionsAlarm::Options& options) { alarmOptions_ = options; }

    RtcmMessageTableModel* messageModel() const { return model_; }
    /// The mountpoints listed from the last source table.
    QStringList mountpoints() const;
    bool alarmShown() const;
    QString alarmText() const;
    QString statusText() const;
    QString relayText() const;

public slots:
    void fetchMountpoints();
    void connectToCaster();
    void disconnectFromCaster();
    /// The robot's position (from its fixes): shown, sent as GGA when enabled.
    void setRoverPosition(double lat_deg, double lon_deg, double height_m);

signals:
    /// The operator changed the settings worth remembering (host, port, user, mountpoint, GGA).
    void settingsEdited();

private:
    void onSourceTable(const gnss::SourceTable& table);
    void onUpdated();
    void onAlarm(bool raised, const QString& text);
    void setBusy(bool connected);

    gnss::RtkCorrectionsSession& session_;
    gnss::CorrectionsAlarm::Options alarmOptions_;
    QLineEdit* host_ = nullptr;
    QSpinBox* port_ = nullptr;
    QLineEdit* user_ = nullptr;
    QLineEdit* password_ = nullptr;
    QComboBox* version_ = nullptr;
    QPushButton* fetch_ = nullptr;
    QTreeWidget* mounts_ = nullptr;
    QLineEdit* mountpoint_ = nullptr;
    QCheckBox* gga_ = nullptr;
    QLabel* rover_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* alarm_ = nullptr;
    QLabel* relay_ = nullptr;
    QTableView* table_ = nullptr;
    RtcmMessageTableModel* model_ = nullptr;
};

} // namespace parkbot::ui::rtk
