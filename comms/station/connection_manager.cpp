#include "parkbot/comms/station/connection_manager.hpp"

#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/core/error.hpp"

#include <QSettings>

#include <algorithm>

namespace parkbot::comms::station {

namespace {
const QString kRecentKey = QStringLiteral("connection/recentUrls");
}

ConnectionManager::ConnectionManager(QSettings* settings, QObject* parent)
    : QObject(parent)
    , settings_(settings)
{
    if (settings_)
        recent_ = settings_->value(kRecentKey).toStringList();
}

ConnectionManager::~ConnectionManager() { disconnectLink(); }

bool ConnectionManager::connectTo(const QString& url, Remember rememberIt)
{
    std::unique_ptr<link::MavlinkLink> next;
    try {
        next = std::make_unique<link::MavlinkLink>(url.trimmed(), vehicle::kStationSysid, vehicle::kStationCompid);
    } catch (const Error& e) {
        emit problem(tr("Cannot connect to %1: %2").arg(url, QString::fromUtf8(e.what())));
        return false;
    }
    disconnectLink();
    link_ = std::move(next);
    url_ = url.trimmed();
    connect(link_.get(), &link::MavlinkLink::problem, this, &ConnectionManager::problem);
    emit linkCreated(link_.get());
    directory_ = std::make_unique<vehicle::VehicleDirectory>(*link_);
    connect(directory_.get(), &vehicle::VehicleDirectory::vehicleAppeared, this, [this](vehicle::VehicleSession* v) {
        emit robotsChanged(robots());
        if (!active_) {
            active_ = v;
            emit activeVehicleChanged(v);
        }
    });
    link_->start();
    directory_->start();
    if (rememberIt == Remember::Yes)
        remember(url_);
    emit opened(url_);
    return true;
}

void ConnectionManager::disconnectLink()
{
    if (!link_)
        return;
    const bool hadActive = active_ != nullptr;
    active_ = nullptr;
    if (hadActive)
        emit activeVehicleChanged(nullptr);
    directory_.reset(); // its sessions go with it
    link_->stop();
    link_.reset();
    url_.clear();
    emit robotsChanged({});
    emit closed();
}

bool ConnectionManager::setActiveVehicle(int sysid)
{
    if (!directory_ || sysid < 1 || sysid > 255)
        return false;
    vehicle::VehicleSession* v = directory_->vehicle(static_cast<std::uint8_t>(sysid));
    if (!v)
        return false;
    if (v != active_) {
        active_ = v;
        emit activeVehicleChanged(v);
    }
    return true;
}

QList<int> ConnectionManager::robots() const
{
    QList<int> ids;
    if (directory_)
        for (const auto* v : directory_->vehicles())
            ids << v->sysid();
    std::sort(ids.begin(), ids.end());
    return ids;
}

void ConnectionManager::remember(const QString& url)
{
    recent_.removeAll(url);
    recent_.prepend(url);
    while (recent_.size() > kMaxRecent)
        recent_.removeLast();
    if (settings_)
        settings_->setValue(kRecentKey, recent_);
    emit recentUrlsChanged(recent_);
}

} // namespace parkbot::comms::station
