#include "parkbot/ui/live/capture_panel.hpp"

#include "parkbot/ui/sunlight_panel.hpp"

#include "parkbot/comms/station/capture_controller.hpp"
#include "parkbot/ui/steady_text.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QButtonGroup>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSpinBox>

namespace parkbot::ui::live {

using comms::station::CaptureStatus;

namespace {
const char* kKeys[] = {"off", "trash", "no-trash"};

QString freeText(qint64 mb)
{
    if (mb < 0)
        return QObject::tr("free space unknown");
    if (mb >= 10 * 1024)
        return QObject::tr("%1 GB free").arg(decimal(double(mb) / 1024.0, 0));
    if (mb >= 1024)
        return QObject::tr("%1 GB free").arg(decimal(double(mb) / 1024.0, 1));
    return QObject::tr("%1 MB free").arg(mb);
}
} // namespace

CapturePanel::CapturePanel(QWidget* parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("capturePanel"));
    applySunlightLook(this);
    auto* grid = new QGridLayout(this);

    QFont big = font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("captureState"));
    state_->setFont(big);
    state_->setWordWrap(true);
    state_->setMargin(4);
    state_->setAutoFillBackground(true);
    state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    grid->addWidget(state_, 0, 0, 1, 2);

    // Three big exclusive buttons with words: the label must be readable at a glance in the sun.
    auto* row = new QHBoxLayout;
    labels_ = new QButtonGroup(this);
    labels_->setExclusive(true);
    const QString names[] = {tr("Off"), tr("Trash"), tr("No trash")};
    const QString tips[] = {tr("Stop saving frames"),
                            tr("Save the camera's frames as trash: drive over litter laid out on the lawn"),
                            tr("Save the camera's frames as no-trash: drive over clean lawn, shade included")};
    for (int i = 0; i < 3; ++i) {
        auto* b = new QPushButton(names[i], this);
        b->setObjectName(QStringLiteral("capture-") + QLatin1String(kKeys[i]));
        b->setCheckable(true);
        b->setMinimumHeight(40);
        b->setToolTip(tips[i]);
        b->setFont(big);
        // The chosen label must stand out in sunlight, not only be a shade darker.
        b->setStyleSheet(QStringLiteral("QPushButton:checked { background: #1a237e; color: white; border: 3px solid black;"
                                        " border-radius: 4px; }"));
        labels_->addButton(b, i);
        row->addWidget(b);
    }
    grid->addLayout(row, 1, 0, 1, 2);
    connect(labels_, &QButtonGroup::idClicked, this, [this](int id) {
        if (!showing_)
            emit labelRequested(id);
    });

    grid->addWidget(new QLabel(tr("Save 1 frame in"), this), 2, 0);
    every_ = new QSpinBox(this);
    every_->setObjectName(QStringLiteral("captureEvery"));
    every_->setRange(1, 100);
    every_->setValue(4);
    every_->setSuffix(tr(" camera frames"));
    every_->setToolTip(tr("Consecutive frames are nearly the same picture: saving every 4th at 20 frames/s keeps 5 a second"));
    every_->setKeyboardTracking(false);
    grid->addWidget(every_, 2, 1);
    connect(every_, &QSpinBox::valueChanged, this, [this](int v) {
        if (!showing_)
            emit everyRequested(v);
    });

    grid->addWidget(new QLabel(tr("Standing still"), this), 3, 0);
    still_ = new QDoubleSpinBox(this);
    still_->setObjectName(QStringLiteral("captureStill"));
    still_->setRange(0.0, 600.0);
    still_->setDecimals(1);
    still_->setSingleStep(1.0);
    still_->setValue(2.0); // the robot's default (CAP_STILL_S) until a robot reports its own
    still_->setPrefix(tr("1 frame in "));
    still_->setSuffix(tr(" s"));
    still_->setSpecialValueText(tr("every frame"));
    still_->setToolTip(tr("While the robot stands still its frames are copies of one picture: keep one in this many "
                          "seconds until it moves 5 cm or turns 5° (lowest: every frame)"));
    still_->setKeyboardTracking(false);
    grid->addWidget(still_, 3, 1);
    connect(still_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!showing_)
            emit stillRequested(v);
    });

    counts_ = new QLabel(this);
    counts_->setObjectName(QStringLiteral("captureCounts"));
    counts_->setWordWrap(true);
    counts_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    QFont mid = font();
    mid.setPointSizeF(mid.pointSizeF() * 1.2);
    counts_->setFont(mid);
    grid->addWidget(counts_, 4, 0, 1, 2);
    outcome_ = new QLabel(this);
    outcome_->setObjectName(QStringLiteral("captureOutcome"));
    outcome_->setWordWrap(true);
    outcome_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    grid->addWidget(outcome_, 5, 0, 1, 2);
    grid->setRowStretch(6, 1);
    setStatus(CaptureStatus{});
}

void CapturePanel::attach(comms::station::CaptureController* capture)
{
    connect(this, &CapturePanel::labelRequested, capture, &comms::station::CaptureController::setLabel);
    connect(this, &CapturePanel::everyRequested, capture, &comms::station::CaptureController::setEvery);
    connect(this, &CapturePanel::stillRequested, capture, &comms::station::CaptureController::setStillInterval);
    connect(capture, &comms::station::CaptureController::statusChanged, this, &CapturePanel::setStatus);
    connect(capture, &comms::station::CaptureController::requestFinished, this, &CapturePanel::showOutcome);
    connect(capture, &comms::station::CaptureController::stillIntervalRead, this, &CapturePanel::showRobotStillInterval);
    connect(capture, &comms::station::CaptureController::robotSaid, this,
            [this](const QString& text) { setSteadyText(outcome_, tr("Robot: %1").arg(text)); });
    setStatus(capture->status());
}

QPushButton* CapturePanel::labelButton(const QString& key) const
{
    for (int i = 0; i < 3; ++i)
        if (key == QLatin1String(kKeys[i]))
            return qobject_cast<QPushButton*>(labels_->button(i));
    return nullptr;
}

QString CapturePanel::stateText() const { return state_->text(); }
QString CapturePanel::countsText() const { return counts_->text(); }
QString CapturePanel::outcomeText() const { return outcome_->text(); }

void CapturePanel::setStatus(const CaptureStatus& s)
{
    showing_ = true;
    shown_ = s;
    if (s.state != CaptureStatus::Unknown)
        lastKnown_ = s;
    QString state;
    QColor background(0xe0, 0xe0, 0xe0);
    switch (s.state) {
    case CaptureStatus::Capturing:
        // The words carry the state; the colour only repeats it.
        state = tr("CAPTURING as %1").arg(s.label == 1 ? tr("TRASH") : tr("NO TRASH"));
        background = s.label == 1 ? QColor(0xff, 0xd5, 0x80) : QColor(0xb8, 0xe6, 0xb8);
        break;
    case CaptureStatus::Ready:
        state = tr("Ready: not capturing");
        break;
    case CaptureStatus::Failed:
        state = tr("STOPPED by an error");
        background = QColor(0xff, 0xb0, 0xb0);
        break;
    case CaptureStatus::NotEnabled:
        state = tr("Not enabled on this robot");
        break;
    default:
        state = lastKnown_.state == CaptureStatus::Capturing
                    ? tr("STATUS UNKNOWN (robot not heard): last seen CAPTURING as %1; it may still be capturing")
                          .arg(lastKnown_.label == 1 ? tr("TRASH") : tr("NO TRASH"))
                    : tr("No capture status from a robot");
        if (lastKnown_.state == CaptureStatus::Capturing)
            background = QColor(0xc8, 0xc8, 0xc8);
        break;
    }
    QPalette pal = state_->palette();
    pal.setColor(QPalette::Window, background);
    state_->setPalette(pal);
    state_->setText(state); // changes rarely: its height follows the text
    const bool usable = s.state == CaptureStatus::Ready || s.state == CaptureStatus::Capturing || s.state == CaptureStatus::Failed;
    for (QAbstractButton* b : labels_->buttons())
        b->setEnabled(usable);
    every_->setEnabled(usable);
    still_->setEnabled(usable);
    // Unknown after capturing: the last label stays checked (greyed), not "Off".
    const CaptureStatus& labelFrom = s.state == CaptureStatus::Unknown ? lastKnown_ : s;
    if (QAbstractButton* b = labels_->button(labelFrom.state == CaptureStatus::Capturing ? labelFrom.label : 0))
        b->setChecked(true);
    if (usable && s.every > 0 && !every_->hasFocus())
        every_->setValue(s.every);
    if (s.state == CaptureStatus::NotEnabled)
        setSteadyText(counts_, tr("Start parkbot-onboard with --capture-dir DIR to capture"));
    else if (s.state == CaptureStatus::Unknown && lastKnown_.state == CaptureStatus::Capturing)
        setSteadyText(counts_, tr("Last known: Trash %1 frames · No trash %2 frames").arg(lastKnown_.trash).arg(lastKnown_.noTrash));
    else if (s.state == CaptureStatus::Unknown)
        setSteadyText(counts_, QStringLiteral("\u2014"));
    else
        setSteadyText(counts_, tr("Trash: %1 frames · No trash: %2 frames\nDropped: %3 · %4")
                                   .arg(s.trash)
                                   .arg(s.noTrash)
                                   .arg(s.dropped)
                                   .arg(freeText(s.free_mb)));
    showing_ = false;
}

void CapturePanel::showOutcome(bool ok, const QString& message)
{
    setSteadyText(outcome_, ok ? message : tr("Failed: %1").arg(message));
    if (!ok)
        setStatus(shown_); // the buttons go back to what the robot does
}

void CapturePanel::showRobotStillInterval(bool known, double seconds, const QString& why)
{
    if (!known) {
        // No answer: a robot whose software has no CAP_STILL_S, or a lossy link (the box keeps its value).
        setSteadyText(outcome_, tr("Standing still: %1; older robot software has none and saves every frame it is set to").arg(why));
        return;
    }
    if (still_->hasFocus())
        return; // the operator is typing a value of their own
    showing_ = true;
    still_->setValue(seconds);
    showing_ = false;
}

} // namespace parkbot::ui::live
