#include "parkbot/ui/security/signing_status_indicator.hpp"

#include "parkbot/comms/link/mavlink_link.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QTimer>

namespace parkbot::ui::security {

QPixmap padlockPixmap(bool closed, int px)
{
    QPixmap pm(px, px);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing, true);
    const double w = px, u = px / 16.0;
    // Shackle: closed sits in the body; open is lifted and swung to the right.
    QPainterPath shackle;
    const double left = 4.5 * u, right = 11.5 * u, top = closed ? 1.5 * u : 0.5 * u;
    const double lift = closed ? 0 : 2.5 * u, shift = closed ? 0 : 3.0 * u;
    shackle.moveTo(left + shift, 8 * u - lift);
    shackle.lineTo(left + shift, 5 * u - lift);
    shackle.arcTo(QRectF(left + shift, top, right - left, 7 * u), 180, -180);
    shackle.lineTo(right + shift, (closed ? 8 : 5) * u - lift);
    p.setPen(QPen(Qt::black, 2.2 * u, Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawPath(shackle);
    p.setPen(QPen(Qt::black, 1.0 * u));
    p.setBrush(closed ? QColor(0x1b, 0x5e, 0x20) : QColor(0xff, 0xb3, 0x00));
    p.drawRoundedRect(QRectF(2.5 * u, 7.5 * u, w - 5 * u, 7.5 * u), 1.2 * u, 1.2 * u);
    p.setBrush(closed ? Qt::white : Qt::black);
    p.drawEllipse(QPointF(w / 2, 11 * u), 1.2 * u, 1.2 * u);
    p.end();
    return pm;
}

SigningStatusIndicator::SigningStatusIndicator(QWidget* parent) : QWidget(parent)
{
    lock_ = new QLabel(this);
    lock_->setObjectName(QStringLiteral("signingLock"));
    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("signingState"));
    QFont bold = state_->font();
    bold.setBold(true);
    state_->setFont(bold);
    rejected_ = new QLabel(this);
    rejected_->setObjectName(QStringLiteral("signingRejected"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    row->addWidget(lock_);
    row->addWidget(state_);
    row->addWidget(rejected_);
    row->addStretch(1);
    setAutoFillBackground(true);
    poll_ = new QTimer(this);
    poll_->setInterval(1000);
    connect(poll_, &QTimer::timeout, this, [this] {
        if (!link_) {
            poll_->stop();
            showState(false, false, {});
            return;
        }
        showState(link_->isSigned(), link_->requiresSigned(), link_->statistics());
    });
    showState(false, false, {});
}

void SigningStatusIndicator::watch(comms::link::MavlinkLink* link)
{
    link_ = link;
    if (link) {
        poll_->start();
        showState(link->isSigned(), link->requiresSigned(), link->statistics());
    } else {
        poll_->stop();
        showState(false, false, {});
    }
}

QString SigningStatusIndicator::text() const
{
    return state_->text() + QLatin1Char(' ') + rejected_->text();
}

void SigningStatusIndicator::showState(bool isSigned, bool requiresSigned, const comms::link::LinkStats& stats)
{
    const int px = std::max(16, fontMetrics().height() + 4);
    lock_->setPixmap(padlockPixmap(isSigned, px));
    if (!isSigned)
        state_->setText(tr("Link NOT signed"));
    else if (requiresSigned)
        state_->setText(tr("Link signed"));
    else
        state_->setText(tr("Link signed (unsigned accepted)"));
    rejected_->setText(tr("rejected: %1").arg(stats.rejectedSignatures));
    const QString tip = tr("MAVLink 2 signing. %1\nRejected frames: %2 unsigned, %3 bad signature (another key), "
                           "%4 replayed or too old.\nSigned frames received: %5.")
                            .arg(isSigned ? (requiresSigned ? tr("Frames are signed; unsigned ones are refused.")
                                                            : tr("Frames are signed; unsigned ones are still accepted."))
                                          : tr("No key: anyone on the link may command the robot."))
                            .arg(stats.rejectedUnsigned)
                            .arg(stats.rejectedBadSignature)
                            .arg(stats.rejectedReplayed)
                            .arg(stats.signedFramesIn);
    setToolTip(tip);
    // Opaque and high contrast; the words and the padlock carry the meaning, the colour only helps.
    const bool trouble = stats.rejectedSignatures > 0 || !isSigned;
    QPalette pal = palette();
    pal.setColor(QPalette::Window, trouble ? QColor(0xff, 0xf3, 0xc4) : QColor(0xe8, 0xf5, 0xe9));
    pal.setColor(QPalette::WindowText, Qt::black);
    setPalette(pal);
}

} // namespace parkbot::ui::security
