#include "parkbot/ui/rtk/boundary_recorder_widget.hpp"

#include "parkbot/comms/station/boundary_recorder.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace parkbot::ui::rtk {

using comms::station::BoundaryRecorder;

BoundaryRecorderWidget::BoundaryRecorderWidget(BoundaryRecorder& recorder, int undoPoints, QWidget* parent)
    : QWidget(parent), recorder_(recorder), undoPoints_(undoPoints)
{
    setAutoFillBackground(true);
    start_ = new QPushButton(tr("&Start recording"), this);
    start_->setObjectName(QStringLiteral("recordStart"));
    start_->setToolTip(tr("Start a new boundary: then drive the robot by hand along the edge"));
    pause_ = new QPushButton(tr("&Pause"), this);
    pause_->setObjectName(QStringLiteral("recordPause"));
    pause_->setToolTip(tr("Stop taking points (e.g. to drive around a tree); press again to resume"));
    undo_ = new QPushButton(tr("&Undo %1 m").arg(decimal(undoPoints * recorder.options().spacing_m, 1)), this);
    undo_->setObjectName(QStringLiteral("recordUndo"));
    undo_->setToolTip(tr("Remove the last %n point(s)", nullptr, undoPoints));
    close_ = new QPushButton(tr("&Close ring"), this);
    close_->setObjectName(QStringLiteral("recordClose"));
    close_->setToolTip(tr("Join the last point to the first and open the ring in the field editor"));
    tally_ = new QLabel(this);
    tally_->setObjectName(QStringLiteral("recordTally"));
    QFont big = tally_->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);
    tally_->setFont(big);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("recordStatus"));
    status_->setWordWrap(true);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("recordError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("QLabel { background: #fff3c4; color: black; padding: 3px; }"));
    error_->hide();

    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {start_, pause_, undo_, close_})
        buttons->addWidget(b);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(tally_);
    layout->addWidget(status_);
    layout->addWidget(error_);
    layout->addStretch(1);
    setMinimumHeight(layout->sizeHint().height() + 3 * fontMetrics().lineSpacing()); // room for a two-line error

    connect(start_, &QPushButton::clicked, this, [this] {
        error_->hide();
        recorder_.start();
    });
    connect(pause_, &QPushButton::clicked, this, [this] {
        if (recorder_.state() == BoundaryRecorder::State::Paused)
            recorder_.resume();
        else
            recorder_.pause();
    });
    connect(undo_, &QPushButton::clicked, this, [this] { recorder_.undo(undoPoints_); });
    connect(close_, &QPushButton::clicked, this, [this] {
        QString why;
        if (recorder_.close(&why)) {
            error_->hide();
        } else {
            error_->setText(tr("Cannot close the ring: %1").arg(why));
            error_->show();
        }
    });
    connect(&recorder_, &BoundaryRecorder::changed, this, &BoundaryRecorderWidget::refresh);
    refresh();
}

QString BoundaryRecorderWidget::statusText() const { return status_->text(); }
QString BoundaryRecorderWidget::tallyText() const { return tally_->text(); }
QString BoundaryRecorderWidget::errorText() const { return error_->isHidden() ? QString() : error_->text(); }

void BoundaryRecorderWidget::refresh()
{
    error_->hide(); // a refused close is about the points of then: any change makes it stale
    const BoundaryRecorder::State s = recorder_.state();
    const bool active = s == BoundaryRecorder::State::Recording || s == BoundaryRecorder::State::Paused;
    start_->setText(active ? tr("&Restart") : tr("&Start recording"));
    pause_->setEnabled(active);
    pause_->setText(s == BoundaryRecorder::State::Paused ? tr("&Resume") : tr("&Pause"));
    undo_->setEnabled(active && recorder_.pointCount() > 0);
    close_->setEnabled(active);
    tally_->setText(tr("Points: %1   Length: %2 m").arg(recorder_.pointCount()).arg(decimal(recorder_.length_m(), 1)));
    status_->setText(recorder_.status());
    // A fix-paused recording is said in words first; the background only adds to it.
    status_->setStyleSheet(recorder_.waitingForFix() ? QStringLiteral("QLabel { background: #ffe0b2; color: black; padding: 3px; font-weight: bold; }")
                                                     : QString());
}

} // namespace parkbot::ui::rtk
