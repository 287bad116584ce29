#include "parkbot/ui/live/readiness_bar.hpp"

#include "parkbot/comms/station/readiness.hpp"

#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>

#include <algorithm>

namespace parkbot::ui::live {

using comms::station::ReadinessState;

namespace {
struct Look {
    const char* symbol;
    QColor background, foreground;
};
Look lookOf(ReadinessState s)
{
    switch (s) {
    case ReadinessState::NotConnected: return {"\u25CB", QColor(60, 60, 60), Qt::white};   // ○
    case ReadinessState::NotReady: return {"\u2716", QColor(150, 0, 0), Qt::white};        // ✖
    case ReadinessState::Ready: return {"\u2714", QColor(0, 110, 0), Qt::white};           // ✔
    case ReadinessState::Running: return {"\u25B6", QColor(0, 60, 160), Qt::white};        // ▶
    case ReadinessState::Paused: return {"\u275A\u275A", QColor(255, 200, 0), Qt::black};  // ❚❚
    case ReadinessState::LinkLost: return {"\u26A0", QColor(255, 120, 0), Qt::black};      // ⚠
    case ReadinessState::Done: return {"\u25A0", QColor(30, 30, 30), Qt::white};           // ■
    case ReadinessState::EStopLatched: return {"\u2716", QColor(200, 0, 0), Qt::white};   // ✖
    case ReadinessState::EStopNotDelivered: return {"\u26A0", QColor(200, 0, 0), Qt::white}; // ⚠
    }
    return {"?", Qt::black, Qt::white};
}
} // namespace

ReadinessBar::ReadinessBar(QWidget* parent)
    : QFrame(parent)
    , state_(new QLabel(this))
    , reasons_(new QLabel(this))
{
    setObjectName(QStringLiteral("readinessBar"));
    setAutoFillBackground(true);
    // Roles of its own: in a QToolBar a widget inherits the Button roles, and the colours set
    // below for Window and WindowText were never drawn (the bar stood light grey in every state).
    setBackgroundRole(QPalette::Window);
    setForegroundRole(QPalette::WindowText);
    state_->setForegroundRole(QPalette::WindowText);
    reasons_->setForegroundRole(QPalette::WindowText);
    setFrameShape(QFrame::Box);
    setLineWidth(2);
    QFont big = font();
    big.setPointSizeF(big.pointSizeF() * 1.8);
    big.setBold(true);
    state_->setFont(big);
    QFont mid = font();
    mid.setPointSizeF(mid.pointSizeF() * 1.3);
    mid.setBold(true);
    reasons_->setFont(mid);
    reasons_->setWordWrap(true);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(12, 6, 12, 6);
    row->addWidget(state_);
    row->addWidget(reasons_, 1);
    // The bar's size must not follow its text: a taller bar shrinks the map below it, and a
    // resized map repaints every cached layer from scratch (measured: 9-17 ms on the GUI thread
    // at each change, the 1 s "holding" at a run's start flipped it twice). So the state label
    // keeps the size of its largest state (the symbols come from fallback fonts of their own
    // heights) and the reasons keep room for two lines.
    QSize largest;
    for (ReadinessState s : comms::station::kAllReadinessStates) {
        state_->setText(QStringLiteral("%1 %2").arg(QString::fromUtf8(lookOf(s).symbol),
                                                   comms::station::readinessName(s).toUpper()));
        largest = largest.expandedTo(state_->sizeHint());
    }
    state_->setMinimumSize(largest);
    reasons_->setMinimumHeight(std::max(largest.height(), 2 * QFontMetrics(mid).lineSpacing()));
    setToolTip(tr("Whether the robot may be started, and what stops it"));
    setReadiness(int(ReadinessState::NotConnected), comms::station::readinessName(ReadinessState::NotConnected),
                 {tr("no link open")});
}

QString ReadinessBar::stateText() const { return state_->text(); }
QString ReadinessBar::reasonsText() const { return reasons_->text(); }

void ReadinessBar::setReadiness(int state, const QString& text, const QStringList& reasons)
{
    stateValue_ = state;
    text_ = text;
    reasonList_ = reasons;
    render();
}

void ReadinessBar::setManualDrive(bool on)
{
    manualDrive_ = on;
    render();
}

void ReadinessBar::render()
{
    const int state = stateValue_;
    const QString& text = text_;
    QStringList reasons = reasonList_;
    if (manualDrive_)
        reasons.prepend(tr("MANUAL DRIVE: the arrow keys drive the robot"));
    const Look look = lookOf(static_cast<ReadinessState>(state));
    QPalette pal = palette();
    pal.setColor(QPalette::Window, look.background);
    pal.setColor(QPalette::WindowText, look.foreground);
    setPalette(pal);
    state_->setPalette(pal);
    reasons_->setPalette(pal);
    state_->setText(QStringLiteral("%1 %2").arg(QString::fromUtf8(look.symbol), text.toUpper()));
    reasons_->setText(reasons.join(QStringLiteral(" \u00B7 ")));
    setAccessibleName(text + QStringLiteral(": ") + reasons.join(QStringLiteral(", ")));
}

} // namespace parkbot::ui::live
