#pragma once
// The station's connection: one MavlinkLink opened from a link URL (docs/link.md; its transport
// runs on the link's worker thread), the robots on it by system id (VehicleDirectory), one of
// them active (the structure is a list, so a fleet needs no new model), and the URLs used
// before, remembered in QSettings (group "connection", key "recentUrls", newest first).

#include "parkbot/comms/link/mavlink_link.hpp"
#include "parkbot/comms/vehicle/vehicle_directory.hpp"

#include <QList>
#include <QObject>
#include <QPointer>
#include <QStringList>

#include <memory>

class QSettings;

namespace parkbot::comms::station {

class ConnectionManager : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxRecent = 8;
    /// settings: where recent URLs live (not owned); nullptr keeps them in memory only.
    explicit ConnectionManager(QSettings* settings = nullptr, QObject* parent = nullptr);
    ~ConnectionManager() override;

    /// Whether a URL goes into the recent list: the demo's loopback port is drawn afresh each
    /// time and became the Connection panel's first choice (a port nothing listens on later).
    enum class Remember { Yes, No };
    /// Opens url (closing any previous link). A bad URL: false, problem() says what is wrong.
    bool connectTo(const QString& url, Remember remember = Remember::Yes);
    void disconnectLink();

    bool isOpen() const { return link_ != nullptr; }
    QString url() const { return url_; }
    link::MavlinkLink* link() const { return link_.get(); }
    vehicle::VehicleDirectory* directory() const { return directory_.get(); }
    /// The robot commands go to (nullptr before one appears).
    vehicle::VehicleSession* activeVehicle() const { return active_; }
    /// Makes another robot of the directory active; false when there is none with that id.
    bool setActiveVehicle(int sysid);
    /// System ids of the robots heard on this link, ascending.
    QList<int> robots() const;
    QStringList recentUrls() const { return recent_; }

signals:
    /// The link exists but nothing reads it yet: connect (directly) what must see every frame
    /// first, such as the records' LinkRecorder and the link's signing. Parent such objects to
    /// the link: it is deleted when the connection closes.
    void linkCreated(parkbot::comms::link::MavlinkLink* link);
    void opened(const QString& url);
    void closed();
    void robotsChanged(const QList<int>& sysids);
    /// The active robot changed (nullptr: none, e.g. after disconnectLink()).
    void activeVehicleChanged(parkbot::comms::vehicle::VehicleSession* vehicle);
    void recentUrlsChanged(const QStringList& urls);
    /// A bad URL, or the link's own problems (port in use, serial device gone...), in words.
    void problem(const QString& message);

private:
    void remember(const QString& url);

    QSettings* settings_;
    QStringList recent_;
    QString url_;
    std::unique_ptr<link::MavlinkLink> link_;
    std::unique_ptr<vehicle::VehicleDirectory> directory_;
    QPointer<vehicle::VehicleSession> active_;
};

} // namespace parkbot::comms::station
