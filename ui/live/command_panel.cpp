#include "parkbot/ui/live/command_panel.hpp"

#include "parkbot/ui/sunlight_panel.hpp"

#include "parkbot/comms/station/run_controller.hpp"
#include "parkbot/mission/mission_state_machine.hpp"
#include "parkbot/ui/live/hold_button.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QResizeEvent>
#include <QShortcut>
#include <QTime>
#include <QVBoxLayout>

#include <algorithm>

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
    names_.insert(QStringLiteral("estop"), tr("E-stop"));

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

    // Up to three buttons a row (as many as their words fit: reflow()) and one line of answers
    // below them: all nine commands fit the Commands dock of a 1366 x 768 screen (one per row
    // with its outcome beside it, Start, Pause and Abort were below the dock's edge).
    grid_ = new QGridLayout;
    grid_->setSpacing(4);
    outer->addLayout(grid_);
    const auto hold = [this](const QString& text) { return new HoldButton(text, this); };
    addCommand(QStringLiteral("upload"), new QPushButton(tr("Upload field"), this), tr("Upload field"),
               tr("Send the planner parameters and the field, and check the robot's plan digest"));
    addCommand(QStringLiteral("arm"), hold(tr("Arm (hold)")), tr("Arm"), tr("Arm the robot: press and hold 1 s"));
    addCommand(QStringLiteral("start"), hold(tr("Start (hold)")), tr("Start"), tr("Start the mission: press and hold 1 s"));
    addCommand(QStringLiteral("pause"), new QPushButton(tr("Pause"), this), tr("Pause"), tr("Stop where it is; resume later"));
    addCommand(QStringLiteral("resume"), hold(tr("Resume (hold)")), tr("Resume"), tr("Continue the mission: press and hold 1 s"));
    // A hold, as every command that ends or restarts a mission: one stray click ended a trial.
    addCommand(QStringLiteral("abort"), hold(tr("Abort (hold)")), tr("Abort"),
               tr("End the mission; the robot stops and disarms: press and hold 1 s"));
    addCommand(QStringLiteral("reset-estop"), hold(tr("Clear e-stop (hold)")), tr("Clear e-stop"),
               tr("Release a latched e-stop (the robot goes to idle): press and hold 1 s"));
    addCommand(QStringLiteral("rake"), hold(tr("Rake cycle (hold)")), tr("Rake cycle"), tr("Run one pickup cycle: press and hold 1 s"));
    addCommand(QStringLiteral("brush"), hold(tr("Brush on/off (hold)")), tr("Brush"), tr("Switch the brush: press and hold 1 s"));
    reflow();

    answers_ = new QLabel(tr("No command sent yet."), this);
    answers_->setObjectName(QStringLiteral("commandAnswers"));
    answers_->setWordWrap(true);
    answers_->setToolTip(tr("The answers to the last two commands, newest first; each button's tooltip has its own"));
    outer->addWidget(answers_);
    outer->addStretch(1);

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

QPushButton* CommandPanel::addCommand(const QString& key, QPushButton* b, const QString& name, const QString& tip)
{
    QFont f = font(); // bold at the normal size: three a row fit a 460 px dock
    f.setBold(true);
    b->setFont(f);
    b->setMinimumHeight(40);
    // The panel, not the button's words, sets the width: reflow() picks the columns they fit.
    b->setSizePolicy(QSizePolicy::Ignored, b->sizePolicy().verticalPolicy());
    b->setToolTip(tip);
    b->setObjectName(key + QStringLiteral("Button"));
    order_ << key; // reflow() puts it in the grid
    buttons_.insert(key, b);
    names_.insert(key, name);
    tips_.insert(key, tip);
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

QString CommandPanel::outcomeText(const QString& key) const { return outcomes_.value(key, QStringLiteral("\u2014")); }

QString CommandPanel::answersText() const { return answers_->text(); }

void CommandPanel::setEStopInWindow(bool inWindow)
{
    // The window's e-stop (and F1) is always visible; a second one here took the room of a
    // row of run commands.
    estop_->setVisible(!inWindow);
}

void CommandPanel::resizeEvent(QResizeEvent* e)
{
    QFrame::resizeEvent(e);
    reflow();
}

void CommandPanel::reflow()
{
    int widest = 0; // the words and a little room (the style's full padding took a column at 460 px)
    for (const QString& key : order_) {
        const QPushButton* b = buttons_.value(key);
        widest = std::max(widest, b->fontMetrics().horizontalAdvance(b->text()) + 2 * b->fontMetrics().averageCharWidth());
    }
    const QMargins m = layout()->contentsMargins();
    const int spacing = std::max(0, grid_->horizontalSpacing());
    const int room = width() - m.left() - m.right();
    const int columns = std::clamp((room + spacing) / std::max(1, widest + spacing), 1, 3);
    if (columns == columns_)
        return;
    columns_ = columns;
    for (const QString& key : order_)
        grid_->removeWidget(buttons_.value(key));
    for (int i = 0; i < order_.size(); ++i)
        grid_->addWidget(buttons_.value(order_[i]), i / columns, i % columns);
    for (int c = 0; c < 3; ++c)
        grid_->setColumnStretch(c, c < columns ? 1 : 0);
}

bool CommandPanel::estopLatchedShown() const { return !latched_->isHidden(); }

void CommandPanel::showCommand(const QString& key, int state, int attempts, double latency_ms, const QString& detail)
{
    if (!names_.contains(key))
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
    outcomes_.insert(key, text);
    if (QPushButton* b = buttons_.value(key))
        b->setToolTip(tips_.value(key) + QLatin1Char('\n') + tr("Last: %1").arg(text));
    answerOrder_.removeAll(key);
    answerOrder_.prepend(key);
    while (answerOrder_.size() > 2)
        answerOrder_.removeLast();
    QStringList lines;
    for (const QString& k : answerOrder_)
        lines << tr("%1: %2").arg(names_.value(k, k), outcomes_.value(k));
    answers_->setText(lines.join(QLatin1Char('\n')));
}

void CommandPanel::setMissionState(int state)
{
    latched_->setVisible(state == static_cast<int>(mission::MissionState::EStopped));
}

} // namespace parkbot::ui::live
