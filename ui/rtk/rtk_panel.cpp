#include "parkbot/ui/rtk/rtk_panel.hpp"

#include "parkbot/ui/rtk/rtcm_message_table_model.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace parkbot::ui::rtk {

namespace {
constexpr const char* kAlarmStyle = "QLabel { background: #b71c1c; color: white; font-weight: bold; padding: 6px; }";
constexpr const char* kErrorStyle = "QLabel { background: #fff3c4; color: black; padding: 3px; }";
} // namespace

RtkPanel::RtkPanel(gnss::RtkCorrectionsSession& session, QWidget* parent) : QWidget(parent), session_(session)
{
    setAutoFillBackground(true);
    host_ = new QLineEdit(this);
    host_->setObjectName(QStringLiteral("casterHost"));
    host_->setPlaceholderText(tr("caster host, e.g. rtk2go.com"));
    host_->setToolTip(tr("The NTRIP caster's host name or address"));
    port_ = new QSpinBox(this);
    port_->setObjectName(QStringLiteral("casterPort"));
    port_->setRange(1, 65535);
    port_->setValue(2101);
    port_->setToolTip(tr("The caster's TCP port (2101 by convention)"));
    user_ = new QLineEdit(this);
    user_->setObjectName(QStringLiteral("casterUser"));
    user_->setToolTip(tr("User name for the caster (Basic authentication)"));
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("casterPassword"));
    password_->setEchoMode(QLineEdit::Password);
    password_->setToolTip(tr("Password for the caster"));
    version_ = new QComboBox(this);
    version_->setObjectName(QStringLiteral("ntripVersion"));
    version_->addItem(tr("NTRIP 2"), 2);
    version_->addItem(tr("NTRIP 1"), 1);
    version_->setToolTip(tr("Protocol version; older casters (and RTKLIB str2str) speak NTRIP 1"));
    fetch_ = new QPushButton(tr("&List mountpoints"), this);
    fetch_->setObjectName(QStringLiteral("fetchMountpoints"));
    fetch_->setToolTip(tr("Ask the caster for its source table"));

    mounts_ = new QTreeWidget(this);
    mounts_->setObjectName(QStringLiteral("mountpoints"));
    mounts_->setHeaderLabels({tr("Mountpoint"), tr("Format"), tr("Systems"), tr("Country"), tr("Needs GGA")});
    mounts_->setRootIsDecorated(false);
    mounts_->setToolTip(tr("The caster's streams; pick one to connect to"));
    mountpoint_ = new QLineEdit(this);
    mountpoint_->setObjectName(QStringLiteral("mountpoint"));
    mountpoint_->setToolTip(tr("The stream to receive; chosen from the list or typed"));
    gga_ = new QCheckBox(tr("Send the robot's position (&GGA)"), this);
    gga_->setObjectName(QStringLiteral("sendGga"));
    gga_->setChecked(true);
    gga_->setToolTip(tr("Network casters need the rover's position to compute corrections for it"));
    rover_ = new QLabel(tr("Robot position: unknown (no GGA until the robot reports a fix)"), this);
    rover_->setObjectName(QStringLiteral("roverPosition"));
    rover_->setWordWrap(true);
    connect_ = new QPushButton(tr("&Connect"), this);
    connect_->setObjectName(QStringLiteral("connectCaster"));
    connect_->setToolTip(tr("Receive the chosen stream and relay it to the robot"));
    disconnect_ = new QPushButton(tr("&Disconnect"), this);
    disconnect_->setObjectName(QStringLiteral("disconnectCaster"));
    disconnect_->setToolTip(tr("Stop receiving corrections"));
    disconnect_->setEnabled(false);

    status_ = new QLabel(tr("Not connected"), this);
    status_->setObjectName(QStringLiteral("rtkStatus"));
    status_->setWordWrap(true);
    alarm_ = new QLabel(this);
    alarm_->setObjectName(QStringLiteral("rtkAlarm"));
    alarm_->setStyleSheet(QLatin1String(kAlarmStyle));
    alarm_->setWordWrap(true);
    alarm_->hide();
    relay_ = new QLabel(tr("Relayed to the robot: 0 B/s"), this);
    relay_->setObjectName(QStringLiteral("rtkRelay"));
    QFont big = relay_->font();
    big.setBold(true);
    relay_->setFont(big);

    model_ = new RtcmMessageTableModel(this);
    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("rtcmMessages"));
    table_->setModel(model_);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setToolTip(tr("Each RTCM message type in the stream: how many, how often, how long since the last one"));

    auto* casterBox = new QGroupBox(tr("Caster"), this);
    auto* form = new QFormLayout(casterBox);
    auto* hostRow = new QHBoxLayout;
    hostRow->addWidget(host_, 1);
    auto* hostLabel = new QLabel(tr("&Host:"), casterBox);
    hostLabel->setBuddy(host_);
    auto* portLabel = new QLabel(tr("&Port:"), casterBox);
    portLabel->setBuddy(port_);
    hostRow->addWidget(portLabel);
    hostRow->addWidget(port_);
    form->addRow(hostLabel, hostRow);
    form->addRow(tr("&User:"), user_);
    form->addRow(tr("Pass&word:"), password_);
    form->addRow(tr("Protocol:"), version_);
    form->addRow(QString(), fetch_);
    form->addRow(mounts_);
    form->addRow(tr("&Mountpoint:"), mountpoint_);
    form->addRow(QString(), gga_);
    form->addRow(rover_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    buttons->addStretch(1);
    form->addRow(buttons);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(alarm_);
    layout->addWidget(casterBox);
    layout->addWidget(status_);
    layout->addWidget(relay_);
    layout->addWidget(table_, 1);

    connect(fetch_, &QPushButton::clicked, this, &RtkPanel::fetchMountpoints);
    connect(connect_, &QPushButton::clicked, this, &RtkPanel::connectToCaster);
    connect(disconnect_, &QPushButton::clicked, this, &RtkPanel::disconnectFromCaster);
    connect(mounts_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (item) {
            mountpoint_->setText(item->text(0));
            emit settingsEdited();
        }
    });
    connect(mounts_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem*) { connectToCaster(); });
    for (QLineEdit* e : {host_, user_, mountpoint_})
        connect(e, &QLineEdit::editingFinished, this, &RtkPanel::settingsEdited);
    connect(gga_, &QCheckBox::toggled, this, &RtkPanel::settingsEdited);

    connect(&session_, &gnss::RtkCorrectionsSession::sourceTableReady, this, &RtkPanel::onSourceTable);
    connect(&session_, &gnss::RtkCorrectionsSession::sourceTableFailed, this, [this](const QString& why) {
        fetch_->setEnabled(true);
        status_->setStyleSheet(QLatin1String(kErrorStyle));
        status_->setText(tr("Could not list the mountpoints: %1").arg(why));
    });
    connect(&session_, &gnss::RtkCorrectionsSession::phaseChanged, this,
            [this](gnss::RtkCorrectionsSession::Phase phase, const QString& text) {
                const bool bad = phase == gnss::RtkCorrectionsSession::Phase::Failed
                              || phase == gnss::RtkCorrectionsSession::Phase::Retrying;
                status_->setStyleSheet(bad ? QLatin1String(kErrorStyle) : QString());
                status_->setText(text);
                if (phase == gnss::RtkCorrectionsSession::Phase::Failed || phase == gnss::RtkCorrectionsSession::Phase::Idle)
                    setBusy(false);
            });
    connect(&session_, &gnss::RtkCorrectionsSession::problem, this, [this](const QString& why) {
        status_->setStyleSheet(QLatin1String(kErrorStyle));
        status_->setText(why);
    });
    connect(&session_, &gnss::RtkCorrectionsSession::updated, this, &RtkPanel::onUpdated);
    connect(&session_, &gnss::RtkCorrectionsSession::alarmChanged, this, &RtkPanel::onAlarm);
}

gnss::RtkCorrectionsSession::Settings RtkPanel::settings() const
{
    gnss::RtkCorrectionsSession::Settings s;
    s.host = host_->text().trimmed();
    s.port = static_cast<quint16>(port_->value());
    s.user = user_->text();
    s.password = password_->text();
    s.mountpoint = mountpoint_->text().trimmed();
    s.ntripVersion = version_->currentData().toInt();
    s.sendGga = gga_->isChecked();
    s.alarm = alarmOptions_;
    return s;
}

void RtkPanel::setSettings(const gnss::RtkCorrectionsSession::Settings& s)
{
    host_->setText(s.host);
    port_->setValue(s.port);
    user_->setText(s.user);
    password_->setText(s.password);
    mountpoint_->setText(s.mountpoint);
    version_->setCurrentIndex(version_->findData(s.ntripVersion));
    gga_->setChecked(s.sendGga);
    alarmOptions_ = s.alarm;
}

QStringList RtkPanel::mountpoints() const
{
    QStringList out;
    for (int i = 0; i < mounts_->topLevelItemCount(); ++i)
        out << mounts_->topLevelItem(i)->text(0);
    return out;
}

bool RtkPanel::alarmShown() const { return !alarm_->isHidden(); }
QString RtkPanel::alarmText() const { return alarm_->text(); }
QString RtkPanel::statusText() const { return status_->text(); }
QString RtkPanel::relayText() const { return relay_->text(); }

void RtkPanel::fetchMountpoints()
{
    fetch_->setEnabled(false);
    status_->setStyleSheet(QString());
    status_->setText(tr("Asking %1:%2 for its mountpoints...").arg(host_->text()).arg(port_->value()));
    session_.fetchSourceTable(settings());
}

void RtkPanel::connectToCaster()
{
    model_->clear();
    onAlarm(false, QString());
    setBusy(true);
    session_.start(settings());
    if (!session_.running())
        setBusy(false); // refused at once (no mountpoint, no host): the reason is in the status line
}

void RtkPanel::disconnectFromCaster()
{
    session_.stop();
    setBusy(false);
    status_->setStyleSheet(QString());
    status_->setText(tr("Not connected"));
}

void RtkPanel::setRoverPosition(double lat_deg, double lon_deg, double height_m)
{
    session_.setRoverPosition(lat_deg, lon_deg, height_m);
    rover_->setText(tr("Robot position: %1, %2 (%3)")
                        .arg(lat_deg, 0, 'f', 7)
                        .arg(lon_deg, 0, 'f', 7)
                        .arg(gga_->isChecked() ? tr("sent as GGA") : tr("not sent")));
}

void RtkPanel::onSourceTable(const gnss::SourceTable& table)
{
    fetch_->setEnabled(true);
    mounts_->clear();
    for (const gnss::SourceTableStream& s : table.streams) {
        auto* item = new QTreeWidgetItem(mounts_);
        item->setText(0, QString::fromStdString(s.mountpoint));
        item->setText(1, QString::fromStdString(s.format + (s.format_details.empty() ? "" : " " + s.format_details)));
        item->setText(2, QString::fromStdString(s.nav_system));
        item->setText(3, QString::fromStdString(s.country));
        item->setText(4, s.nmea_required ? tr("yes") : tr("no"));
        item->setToolTip(0, QString::fromStdString(s.identifier));
    }
    for (int c = 0; c < mounts_->columnCount(); ++c)
        mounts_->resizeColumnToContents(c);
    status_->setStyleSheet(QString());
    status_->setText(table.streams.empty() ? tr("The caster lists no mountpoints")
                                           : tr("Mountpoints listed: %1. Pick one and Connect.").arg(
                                                static_cast<int>(table.streams.size())));
}

void RtkPanel::onUpdated()
{
    model_->setRows(session_.messageRows());
    const auto age = session_.correctionAge_s();
    relay_->setText(tr("Relayed to the robot: %1 B/s (%2 messages, %3 kB); last %4; CRC errors %5")
                        .arg(decimal(session_.relayedBytesPerSecond(), 0))
                        .arg(session_.relayedMessages())
                        .arg(decimal(static_cast<double>(session_.relayedBytes()) / 1000.0, 1))
                        .arg(age ? tr("%1 s ago").arg(decimal(*age, 1)) : tr("none yet"))
                        .arg(session_.crcErrors()));
    if (alarmShown()) {
        const double t = session_.now_s();
        const double steady = session_.alarm().steady_s(t);
        alarm_->setText(steady > 0 ? tr("\u26a0 CORRECTIONS STOPPED, now resuming: %1 s of steady data (clears after %2 s)")
                                         .arg(decimal(steady, 0))
                                         .arg(decimal(session_.alarm().options().clearAfter_s, 0))
                           : session_.relayedMessages() == 0
                               // None ever came: nothing "stopped" (the robot may have its own).
                               ? tr("\u26a0 NO CORRECTIONS from the caster for %1 s: check host, port and mountpoint.")
                                     .arg(decimal(session_.alarm().silence_s(t), 0))
                               : tr("\u26a0 CORRECTIONS STOPPED: none for %1 s. The robot loses RTK fixed soon.")
                                     .arg(decimal(session_.alarm().silence_s(t), 0)));
    }
}

void RtkPanel::onAlarm(bool raised, const QString& text)
{
    alarm_->setVisible(raised);
    if (raised)
        alarm_->setText(session_.relayedMessages() == 0 ? tr("\u26a0 NO CORRECTIONS from the caster yet: %1").arg(text)
                                                        : tr("\u26a0 CORRECTIONS STOPPED: %1").arg(text));
}

void RtkPanel::setBusy(bool connected)
{
    connect_->setEnabled(!connected);
    disconnect_->setEnabled(connected);
}

} // namespace parkbot::ui::rtk
