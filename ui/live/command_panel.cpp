#include "parkbot/ui/live/command_panel.hpp"

#include "parkbot/ui/sunlight_panel.hpp"

#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/ui/live/hold_button.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QShortcut>
#include <QTime>
#include <QVBoxLayout>

namespace parkbot::ui::live {

using comms::station::RunController;

CommandPanel::CommandPanel(QWidget* parent)
    : QFrame(parent)
{
    setObjectName(QStringLiteral("commandPanel"));
    applySunlightLook(this);
    auto* outer = new QVBoxLayout(this);

    estop_ = new QPushButton(tr("E-STOP  (F1)"), this);
    estop_->setObjectName(QStringLiteral("estopButton"));
    QFont big = font();
    big.setPointSizeF(big.pointSizeF() * 2.0);
    big.setBold(true);
    estop_->setFont(big);
    estop_->setMinimumHeight(72);
    estop_->setStyleSheet(QStringLiteral("QPushButton { background: #d00000; color: white; border: 4px solid black; }"
                                         "QPushButton:pressed { background: #800000; }"));
    estop_->setToolTip(tr("Emergency stop: the robot stops at once and stays stopped until the e-stop is cleared. "
                          "F1 works from any panel."));
    // Acts on press, never on release: no confirmation, no delay.
    connect(estop_, &QPushButton::pressed, this, &CommandPanel::estopRequested);
    shortcut_ = new QShortcut(QKeySequence(Qt::Key_F1), this, nullptr, nullptr, Qt::ApplicationShortcut);
    shortcut_->setAutoRepeat(false);
    connect(shortcut_, &QShortcut::activated, this, &CommandPanel::estopRequested);
    outer->addWidget(estop_);
    auto* estopOutcome = new QLabel(this);
    estopOutcome->setWordWrap(true);
    outcomes_.insert(QStringLiteral("estop"), estopOutcome);
    outer->addWidget(estopOutcome);

    latched_ = new QLabel(tr("⚠ E-STOP LATCHED — hold “Clear e-stop” to release"), this);
    latched_->setAutoFillBackground(true);
    QPalette lp = latched_->palette();
    lp.setColor(QPalette::Window, Qt::black);
    lp.setColor(QPalette::WindowText, QColor(255, 220, 0));
    latched_->setPalette(lp);
    QFont mid = font();
    mid.setPointSizeF(mid.pointSizeF() * 1.4);
    mid.setBold(true);
    latched_->setFont(mid);
    latched_->setMargin(6);
    latched_->setWordWrap(true);
    latched_->hide();
    outer->addWidget(latched_);

    grid_ = new QGridLayout;
    outer->addLayout(grid_);
    const auto hold = [this](const QString& text) { return new HoldButton(text, this); };
    addCommand(QStringLiteral("upload"), new QPushButton(tr("Upload field"), this),
               tr("Send the planner parameters and the field, and check the robot's plan digest"), 0, 0);
    addCommand(QStringLiteral("arm"), hold(tr("Arm (hold)")), tr("Arm the robot: press and hold 1 s"), 1, 0);
    addCommand(QStringLiteral("start"), hold(tr("Start (hold)")), tr("Start the mission: press and hold 1 s"), 2, 0);
    addCommand(QStringLiteral("pause"), new QPushButton(tr("Pause"), this), tr("Stop where it is; resume later"), 3, 0);
    addCommand(QStringLiteral("resume"), hold(tr("Resume (hold)")), tr("Continue the mission: press and hold 1 s"), 4, 0);
    // A hold, as every command that ends or restarts a mission: one stray click ended a trial.
    addCommand(QStringLiteral("abort"), hold(tr("Abort (hold)")), tr("End the mission; the robot stops and disarms: press and hold 1 s"), 5, 0);
    addCommand(QStringLiteral("reset-estop"), hold(tr("Clear e-stop (hold)")),
               tr("Release a latched e-stop (the robot goes to idle): press and hold 1 s"), 6, 0);
    addCommand(QStringLiteral("rake"), hold(tr("Rake cycle (hold)")), tr("Run one pickup cycle: press and hold 1 s"), 7, 0);
    addCommand(QStringLiteral("brush"), hold(tr("Brush on/off (hold)")), tr("Switch the brush: press and hold 1 s"), 8, 0);
    grid_->setColumnStretch(1, 1);

    const auto confirmedOrClicked = [this](const QString& key, auto signal) {
        QPushButton* b = buttons_.value(key);
        if (auto* h = qobject_cast<HoldButton*>(b))
            connect(h, &HoldButton::confirmed, this, signal);
        else
            connect(b, &QPushButton::clicked, this, signal);
    };
    confirmedOrClicked(QStringLiteral("upload"), &CommandPanel::uploadRequested);
    confirmedOrClicked(QStringLiteral("arm"), &CommandPanel::armRequested);
    confirmedOrClicked(QStringLiteral("start"), &CommandPanel::startRequested);
    confirmedOrClicked(QStringLiteral("pause"), &CommandPanel::pauseRequested);
    confirmedOrClicked(QStringLiteral("resume"), &CommandPanel::resumeRequested);
    confirmedOrClicked(QStringLiteral("abort"), &CommandPanel::abortRequested);
    confirmedOrClicked(QStringLiteral("reset-estop"), &CommandPanel::resetEStopRequested);
    confirmedOrClicked(QStringLiteral("rake"), &CommandPanel::rakeRequested);
    connect(static_cast<HoldButton*>(buttons_.value(QStringLiteral("brush"))), &HoldButton::confirmed, this, [this] {
        brushOn_ = !brushOn_;
        emit brushRequested(brushOn_);
    });
}

QPushButton* CommandPanel::addCommand(const QString& key, QPushButton* b, const QString& tip, int row, int column)
{
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.2);
    f.setBold(true);
    b->setFont(f);
    b->setMinimumHeight(40);
    b->setToolTip(tip);
    b->setObjectName(key + QStringLiteral("Button"));
    auto* outcome = new QLabel(QStringLiteral("\u2014"), this);
    outcome->setWordWrap(true);
    outcome->setToolTip(tr("The last outcome of this command"));
    grid_->addWidget(b, row, column);
    grid_->addWidget(outcome, row, column + 1);
    buttons_.insert(key, b);
    outcomes_.insert(key, outcome);
    return b;
}

void CommandPanel::attach(RunController* run)
{
    connect(this, &CommandPanel::uploadRequested, run, &RunController::upload);
    connect(this, &CommandPanel::armRequested, run, &RunController::arm);
    connect(this, &CommandPanel::startRequested, run, &RunController::start);
    connect(this, &CommandPanel::pauseRequested, run, &RunController::pause);
    connect(this, &CommandPanel::resumeRequested, run, &RunController::resume);
    connect(this, &CommandPanel::abortRequested, run, &RunController::abort);
    connect(this, &CommandPanel::estopRequested, run, &RunController::estop);
    connect(this, &CommandPanel::resetEStopRequested, run, &RunController::resetEStop);
    connect(this, &CommandPanel::rakeRequested, run, &RunController::rakeCycle);
    connect(this, &CommandPanel::brushRequested, run, &RunController::setBrush);
    connect(run, &RunController::commandChanged, this, &CommandPanel::showCommand);
}

QString CommandPanel::outcomeText(const QString& key) const
{
    const QLabel* l = outcomes_.value(key);
    return l ? l->text() : QString();
}

void CommandPanel::setCompactEStop(bool compact)
{
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * (compact ? 1.3 : 2.0));
    f.setBold(true);
    estop_->setFont(f);
    estop_->setMinimumHeight(compact ? 44 : 72);
}

bool CommandPanel::estopLatchedShown() const { return !latched_->isHidden(); }

void CommandPanel::showCommand(const QString& key, int state, int attempts, double latency_ms, const QString& detail)
{
    QLabel* l = outcomes_.value(key);
    if (!l)
        return;
    QString text;
    switch (static_cast<RunController::CommandState>(state)) {
    case RunController::CommandState::Pending:
        text = attempts > 1 ? tr("\u2026 pending, attempt %1: %2").arg(attempts).arg(detail) : tr("\u2026 pending: %1").arg(detail);
        break;
    case RunController::CommandState::Acknowledged:
        text = tr("\u2714 acknowledged in %1 ms%2: %3")
                   .arg(decimal(latency_ms, 0))
                   .arg(attempts > 1 ? tr(" after %1 attempts").arg(attempts) : QString())
                   .arg(detail);
        break;
    case RunController::CommandState::Failed: text = tr("\u2716 failed: %1").arg(detail); break;
    }
    // When it was answered: an outcome from an hour ago looked like the answer to this press.
    if (static_cast<RunController::CommandState>(state) != RunController::CommandState::Pending)
        text += QStringLiteral(" (%1)").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")));
    l->setText(text);
    l->setToolTip(text);
}

void CommandPanel::setMissionState(int state)
{
    latched_->setVisible(state == static_cast<int>(mission::MissionState::EStopped));
}

} // namespace parkbot::ui::live
