#include "parkbot/ui/live/status_panel.hpp"

#include "parkbot/ui/sunlight_panel.hpp"

#include "parkbot/ui/steady_text.hpp"

#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QGridLayout>
#include <QVBoxLayout>
#include <QLabel>
#include <QProgressBar>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::live {

namespace {
QString orDash(bool known, const QString& text) { return known ? text : QStringLiteral("\u2014"); }
} // namespace

StatusPanel::StatusPanel(QWidget* parent)
    : QFrame(parent)
{
    setObjectName(QStringLiteral("statusPanel"));
    applySunlightLook(this);
    auto* outer = new QVBoxLayout(this);
    auto* grid = new QGridLayout;
    grid->setColumnStretch(1, 1);

    QFont title = font();
    title.setPointSizeF(title.pointSizeF() * 1.2);
    QFont big = font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);

    // The fix badge: the fix in words and colour, then satellites and correction age on a
    // second line ("RTK FIXED" / "18 sats · corr 0.8 s"), so a narrow dock never clips it.
    fix_ = new QLabel(this);
    fix_->setObjectName(QStringLiteral("fixBadge"));
    fix_->setFont(big);
    fix_->setAlignment(Qt::AlignCenter);
    fix_->setAutoFillBackground(true);
    fix_->setMargin(6);
    // Lines of its own, not word wrap: a wrapped label in the panel's scroll area was given the
    // height of many more lines (two lines took 150 px of a 768 px screen, and the rows below
    // needed scrolling). Each line is short; a narrower dock scrolls sideways, never clips.
    fix_->setWordWrap(false);
    fix_->setToolTip(tr("GNSS fix: the robot drives its mission only with RTK fixed. Satellites used in the fix; "
                        "age of the RTK corrections the receiver has"));
    outer->addWidget(fix_);
    outer->addLayout(grid);
    values_.insert(QStringLiteral("fix"), fix_);

    // Values wrap (never clipped at the dock's edge); the title column keeps its words.
    const auto row = [&](const QString& key, const QString& name, const QString& tip) {
        const int r = grid->rowCount();
        auto* t = new QLabel(name, this);
        t->setFont(title);
        t->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        auto* v = new QLabel(QStringLiteral("\u2014"), this);
        v->setFont(big);
        v->setWordWrap(true);
        v->setAlignment(Qt::AlignLeft | Qt::AlignTop); // a wrapped value starts on its title's line
        v->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        v->setMinimumWidth(120);
        v->setToolTip(tip);
        t->setToolTip(tip);
        grid->addWidget(t, r, 0);
        grid->addWidget(v, r, 1);
        values_.insert(key, v);
    };
    row(QStringLiteral("mode"), tr("Mission"), tr("The robot's mission state"));
    // The link second: on a short screen the last rows need scrolling, and a failing link
    // matters more than the figures below it.
    row(QStringLiteral("link"), tr("Link"), tr("Frame loss, radio signal (RADIO_STATUS) and command round trip"));
    row(QStringLiteral("hacc"), tr("Accuracy"), tr("Horizontal accuracy the receiver reports (1 sigma)"));
    row(QStringLiteral("battery"), tr("Battery"), tr("Battery charge and voltage"));
    row(QStringLiteral("speed"), tr("Speed"), tr("Ground speed"));
    row(QStringLiteral("crosstrack"), tr("Cross-track"), tr("Distance from the planned path"));
    row(QStringLiteral("progress"), tr("Progress"), tr("Path legs done of all legs"));
    row(QStringLiteral("digest"), tr("Plan"), tr("The robot's plan digest against the station's"));
    row(QStringLiteral("bandwidth"), tr("Bandwidth"), tr("Bytes per second in and out against the 5 KB/s radio budget"));
    bandwidth_ = new QProgressBar(this);
    bandwidth_->setRange(0, 100);
    bandwidth_->setFormat(tr("%p % of the radio budget"));
    bandwidth_->setToolTip(values_.value(QStringLiteral("bandwidth"))->toolTip());
    grid->addWidget(bandwidth_, grid->rowCount(), 0, 1, 2);
    outer->addStretch(1); // room to spare stays below, the badge keeps its lines' height
    setSnapshot({});
}

QString StatusPanel::fixName(int fixType)
{
    switch (fixType) {
    case 6: return tr("RTK FIXED");
    case 5: return tr("RTK FLOAT");
    case 4: return tr("DGPS");
    case 3: return tr("GPS 3D (no corrections)");
    case 2: return tr("GPS 2D");
    case -1: return tr("NO GNSS REPORT");
    default: return tr("NO FIX");
    }
}

QString StatusPanel::missionStateText(int missionState)
{
    using mission::MissionState;
    switch (static_cast<MissionState>(missionState)) {
    case MissionState::Idle: return tr("idle");
    case MissionState::Armed: return tr("armed");
    case MissionState::Running: return tr("running");
    case MissionState::Paused: return tr("paused");
    case MissionState::Picking: return tr("picking");
    case MissionState::Done: return tr("done");
    case MissionState::Holding: return tr("holding");
    case MissionState::EStopped: return tr("e-stopped");
    }
    return tr("state %1").arg(missionState); // a newer robot's state this station does not know
}

QString StatusPanel::valueText(const QString& field) const
{
    if (field == QLatin1String("satellites"))
        return satellitesText_;
    if (field == QLatin1String("correction"))
        return correctionText_;
    const QLabel* l = values_.value(field);
    return l ? l->text() : QString();
}

void StatusPanel::setSnapshot(const comms::station::RobotSnapshot& s)
{
    // A robot not heard for a while: every value below is its last word, and says so (the
    // audit saw a green RTK FIXED and "running" on screen through a 100 s outage).
    const bool lost = s.sysid > 0 && !s.linkAlive;
    // The outage's longer words ("... (last known, 42 s ago)") made rows taller; heard again,
    // they give the room back (setSteadyText never shrinks by itself).
    if (lost != shownLost_) {
        shownLost_ = lost;
        for (QLabel* v : std::as_const(values_))
            if (v != fix_)
                releaseSteadyHeight(v);
    }
    const QString heardAgo = tr("%1 s ago").arg(decimal(std::max(0.0, s.lastHeard_s), 0));
    // Fix: colour AND words
    QColor bg = QColor(200, 0, 0), fg = Qt::white;
    if (lost)
        bg = QColor(90, 90, 90);
    else if (s.fixType == 6)
        bg = QColor(0, 130, 0);
    else if (s.fixType == 5)
        bg = QColor(255, 140, 0), fg = Qt::black;
    else if (s.fixType == 4)
        bg = QColor(255, 230, 0), fg = Qt::black;
    QPalette pal = fix_->palette();
    pal.setColor(QPalette::Window, bg);
    pal.setColor(QPalette::WindowText, fg);
    fix_->setPalette(pal);
    satellitesText_ = s.satellites < 0 ? tr("sats n/a") : tr("%n sats", nullptr, s.satellites);
    correctionText_ = s.correctionAge_s < 0 ? tr("corr n/a") : tr("corr %1 s").arg(decimal(s.correctionAge_s, 1));
    setSteadyText(fix_, lost ? tr("LAST KNOWN (%1):\n%2\n%3 \u00B7 %4").arg(heardAgo, fixName(s.fixType), satellitesText_, correctionText_)
                             : tr("%1\n%2 \u00B7 %3").arg(fixName(s.fixType), satellitesText_, correctionText_));
    for (QLabel* v : std::as_const(values_)) {
        if (v == fix_)
            continue;
        QPalette vp = v->palette();
        vp.setColor(QPalette::WindowText, lost ? QColor(110, 110, 110) : palette().color(QPalette::WindowText));
        v->setPalette(vp);
    }

    const auto set = [this](const char* key, const QString& text) { setSteadyText(values_.value(QLatin1String(key)), text); };
    const QString mode = s.missionState < 0 ? QStringLiteral("\u2014") : missionStateText(s.missionState) + (s.armed ? tr(" (armed)") : QString());
    set("mode", lost && s.missionState >= 0 ? tr("%1 (last known, %2)").arg(mode, heardAgo) : mode);
    set("hacc", orDash(s.hAcc_m >= 0, s.hAcc_m < 1 ? tr("%1 cm").arg(decimal(s.hAcc_m * 100, 1)) : tr("%1 m").arg(decimal(s.hAcc_m, 2))));
    set("battery", orDash(s.battery_pct >= 0, tr("%1 % (%2 V)").arg(decimal(s.battery_pct, 0)).arg(decimal(s.battery_V, 1))));
    // A robot that stopped sending positions (its simulation ended, a stream switched off) keeps
    // its last speed on screen: past kStalePose_s it says how old the figure is.
    const QString speed = tr("%1 m/s").arg(decimal(s.speed_mps, 2));
    set("speed", orDash(s.hasPose, s.poseAge_s > kStalePose_s ? tr("%1 (%2 s old)").arg(speed).arg(decimal(s.poseAge_s, 0)) : speed));
    set("crosstrack", orDash(s.hasCrossTrack, tr("%1 cm").arg(decimal(s.crossTrack_m * 100, 1))));
    // MISSION_CURRENT names the leg being driven, so a finished mission stood at "99 % (leg 81 of 82)".
    const bool done = s.missionState == static_cast<int>(mission::MissionState::Done);
    set("progress", s.missionTotal <= 0 ? QStringLiteral("\u2014")
                    : done ? tr("100 % (all %1 legs)").arg(s.missionTotal)
                           : tr("%1 % (leg %2 of %3)").arg(decimal(s.progress() * 100, 0)).arg(s.missionSeq).arg(s.missionTotal));
    if (s.sysid <= 0)
        set("link", QStringLiteral("\u2014")); // no robot yet: no loss to speak of
    else if (lost)
        set("link", tr("NOTHING HEARD for %1 s").arg(decimal(std::max(0.0, s.lastHeard_s), 0)));
    else
        set("link", tr("%1 lost \u00B7 RSSI %2 \u00B7 RTT %3")
                        .arg(tr("%1 %").arg(decimal(s.loss * 100, 1)))
                        .arg(s.rssi < 0 ? tr("n/a") : QString::number(s.rssi))
                        .arg(s.roundTrip_ms < 0 ? tr("n/a") : tr("%1 ms").arg(decimal(s.roundTrip_ms, 0))));
    const double total = s.in_Bps + s.out_Bps;
    // The total against the budget first; its parts after (the whole line wrapped in a 460 px dock).
    set("bandwidth", tr("%1 of %2 KB/s (in %3, out %4)")
                         .arg(decimal(total / 1000, 2))
                         .arg(decimal(s.budget_Bps / 1000, 1))
                         .arg(decimal(s.in_Bps / 1000, 2))
                         .arg(decimal(s.out_Bps / 1000, 2)));
    const int percent = s.budget_Bps > 0 ? int(std::lround(100 * total / s.budget_Bps)) : 0;
    bandwidth_->setValue(std::clamp(percent, 0, 100));
    // Over the budget the bar cannot grow further, so it says so in words (and in colour).
    const bool over = percent > 100;
    bandwidth_->setFormat(over ? tr("\u26A0 OVER the radio budget: %1 % (lower the stream rates)").arg(percent)
                               : tr("%p % of the radio budget"));
    bandwidth_->setStyleSheet(over ? QStringLiteral("QProgressBar::chunk { background: #c04000; } QProgressBar { font-weight: bold; }")
                                   : QString());
    robotDigest_ = s.robotDigest;
    showDigest();
}

void StatusPanel::setStationDigest(const QString& digest)
{
    stationDigest_ = digest;
    showDigest();
}

void StatusPanel::showDigest()
{
    QString text;
    if (robotDigest_.isEmpty())
        text = tr("robot: not reported");
    else if (stationDigest_.isEmpty())
        text = tr("robot %1 (no station plan)").arg(robotDigest_);
    else if (robotDigest_ == stationDigest_)
        text = tr("\u2714 digests agree (%1)").arg(robotDigest_);
    else
        text = tr("\u2716 digests differ: robot %1, station %2").arg(robotDigest_, stationDigest_);
    setSteadyText(values_.value(QStringLiteral("digest")), text);
}

} // namespace parkbot::ui::live
