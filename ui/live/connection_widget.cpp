#include "parkbot/ui/live/connection_widget.hpp"

#include "parkbot/comms/station/connection_manager.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>

namespace parkbot::ui::live {

using comms::station::ConnectionManager;

ConnectionWidget::ConnectionWidget(ConnectionManager& manager, QWidget* parent)
    : QWidget(parent)
    , manager_(manager)
    , url_(new QComboBox(this))
    , connect_(new QPushButton(tr("Connect"), this))
    , robots_(new QListWidget(this))
    , status_(new QLabel(tr("Not connected"), this))
{
    url_->setEditable(true);
    url_->addItems(manager_.recentUrls());
    if (url_->count() == 0)
        url_->setEditText(QStringLiteral("udp://:14550"));
    url_->lineEdit()->setPlaceholderText(QStringLiteral("udp://:14550"));
    const QString forms = tr("Link URL forms:\n"
                             "udp://:14550  listen on UDP port 14550\n"
                             "udp://HOST:PORT  send to a robot\n"
                             "tcp://HOST:PORT  TCP client;  tcp://:PORT  TCP server\n"
                             "serial:///dev/ttyUSB0?baud=57600  telemetry radio");
    url_->setToolTip(forms);
    connect_->setToolTip(tr("Open or close the link"));
    robots_->setToolTip(tr("Robots heard on this link by system id; commands go to the selected one"));
    status_->setWordWrap(true);
    auto* hint = new QLabel(forms, this);
    hint->setWordWrap(true);
    auto* form = new QFormLayout(this);
    form->addRow(tr("&Link:"), url_);
    form->addRow(QString(), connect_);
    form->addRow(QString(), hint);
    form->addRow(tr("&Robots:"), robots_);
    form->addRow(QString(), status_);

    connect(connect_, &QPushButton::clicked, this, &ConnectionWidget::toggle);
    connect(url_->lineEdit(), &QLineEdit::returnPressed, this, [this] {
        if (!manager_.isOpen())
            toggle();
    });
    connect(&manager_, &ConnectionManager::opened, this, [this](const QString& url) {
        // The box shows the link that is open, whoever opened it (the demo opens its own port).
        url_->setEditText(url);
        connect_->setText(tr("Disconnect"));
        status_->setText(tr("Listening on %1: waiting for a robot's heartbeat").arg(url));
    });
    connect(&manager_, &ConnectionManager::closed, this, [this] {
        connect_->setText(tr("Connect"));
        status_->setText(tr("Not connected"));
    });
    connect(&manager_, &ConnectionManager::problem, this, [this](const QString& m) { status_->setText(QStringLiteral("\u26A0 ") + m); });
    connect(&manager_, &ConnectionManager::robotsChanged, this, &ConnectionWidget::showRobots);
    connect(&manager_, &ConnectionManager::recentUrlsChanged, this, [this](const QStringList& urls) {
        const QString current = url_->currentText();
        url_->clear();
        url_->addItems(urls);
        url_->setEditText(current);
    });
    connect(&manager_, &ConnectionManager::activeVehicleChanged, this, [this](auto* v) {
        if (v)
            status_->setText(tr("Connected to robot %1 on %2").arg(v->sysid()).arg(manager_.url()));
        showRobots(manager_.robots());
    });
    connect(robots_, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { manager_.setActiveVehicle(item->data(Qt::UserRole).toInt()); });
}

QString ConnectionWidget::statusText() const { return status_->text(); }

void ConnectionWidget::toggle()
{
    if (manager_.isOpen())
        manager_.disconnectLink();
    else
        manager_.connectTo(url_->currentText());
}

void ConnectionWidget::showRobots(const QList<int>& sysids)
{
    robots_->clear();
    const int active = manager_.activeVehicle() ? manager_.activeVehicle()->sysid() : -1;
    for (int id : sysids) {
        auto* item = new QListWidgetItem(id == active ? tr("\u25B6 Robot %1 (active)").arg(id) : tr("Robot %1").arg(id), robots_);
        item->setData(Qt::UserRole, id);
        if (id == active)
            robots_->setCurrentItem(item);
    }
}

} // namespace parkbot::ui::live
