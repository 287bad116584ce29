#pragma once
// Connecting to a robot: a link URL in the forms of docs/link.md (typed, or picked from the
// recent ones), Connect / Disconnect, and the robots heard on the link by system id, the active
// one selected. All through comms::station::ConnectionManager (this widget opens nothing itself).

#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace parkbot::comms::station {
class ConnectionManager;
}

namespace parkbot::ui::live {

class ConnectionWidget : public QWidget {
    Q_OBJECT
public:
    explicit ConnectionWidget(comms::station::ConnectionManager& manager, QWidget* parent = nullptr);
    QComboBox* urlBox() const { return url_; }
    QPushButton* connectButton() const { return connect_; }
    QListWidget* robotList() const { return robots_; }
    QString statusText() const;

private:
    void toggle();
    void showRobots(const QList<int>& sysids);
    comms::station::ConnectionManager& manager_;
    QComboBox* url_;
    QPushButton* connect_;
    QListWidget* robots_;
    QLabel* status_;
};

} // namespace parkbot::ui::live
