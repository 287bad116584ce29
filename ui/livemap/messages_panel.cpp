#include "parkbot/ui/livemap/messages_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollBar>
#include <QTimer>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

namespace parkbot::ui::livemap {

QIcon severityIcon(int severity, int px)
{
    QPixmap pm(px, px);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing, true);
    const QRectF r(1.5, 1.5, px - 3.0, px - 3.0);
    const QPointF c = r.center();
    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(std::max(7, static_cast<int>(px * 0.62)));
    p.setFont(f);
    p.setPen(QPen(Qt::black, 1.5));
    if (severity <= 2) { // octagon, white "!"
        QPolygonF oct;
        for (int k = 0; k < 8; ++k) {
            const double a = (22.5 + 45.0 * k) * 3.14159265358979323846 / 180.0;
            oct << QPointF(c.x() + r.width() / 2 * std::cos(a), c.y() + r.height() / 2 * std::sin(a));
        }
        p.setBrush(QColor(0xb7, 0x1c, 0x1c));
        p.drawPolygon(oct);
        p.setPen(Qt::white);
        p.drawText(r, Qt::AlignCenter, QStringLiteral("!"));
    } else if (severity == 3) { // circle with a white cross
        p.setBrush(QColor(0xd3, 0x2f, 0x2f));
        p.drawEllipse(r);
        p.setPen(QPen(Qt::white, std::max(1.5, px / 9.0), Qt::SolidLine, Qt::RoundCap));
        const double d = r.width() * 0.22;
        p.drawLine(QPointF(c.x() - d, c.y() - d), QPointF(c.x() + d, c.y() + d));
        p.drawLine(QPointF(c.x() - d, c.y() + d), QPointF(c.x() + d, c.y() - d));
    } else if (severity == 4) { // triangle, black "!"
        QPolygonF tri;
        tri << QPointF(c.x(), r.top()) << r.bottomRight() << r.bottomLeft();
        p.setBrush(QColor(0xff, 0xb3, 0x00));
        p.drawPolygon(tri);
        p.setPen(Qt::black);
        p.drawText(r.adjusted(0, r.height() * 0.25, 0, 0), Qt::AlignCenter, QStringLiteral("!"));
    } else if (severity <= 6) { // round "i"
        p.setBrush(severity == 5 ? QColor(0x15, 0x65, 0xc0) : QColor(0x61, 0x61, 0x61));
        p.drawEllipse(r);
        p.setPen(Qt::white);
        p.drawText(r, Qt::AlignCenter, QStringLiteral("i"));
    } else { // debug: a small hollow square
        p.setBrush(Qt::white);
        p.drawRect(r.adjusted(r.width() * 0.2, r.height() * 0.2, -r.width() * 0.2, -r.height() * 0.2));
    }
    p.end();
    return QIcon(pm);
}

MessageFilterProxy::MessageFilterProxy(QObject* parent)
    : QSortFilterProxyModel(parent)
{
    setDynamicSortFilter(true);
    // Drawn once per severity: data() runs for every visible row on every repaint.
    for (int sev = 0; sev < 8; ++sev)
        icons_[static_cast<std::size_t>(sev)] = severityIcon(sev);
}

void MessageFilterProxy::setMaxSeverity(int severity)
{
    maxSeverity_ = std::clamp(severity, 0, 7);
    invalidateRowsFilter();
}

void MessageFilterProxy::setText(const QString& text)
{
    text_ = text.trimmed();
    invalidateRowsFilter();
}

bool MessageFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const QAbstractItemModel* m = sourceModel();
    const QModelIndex sev = m->index(sourceRow, MessageLogModel::ColSeverity, sourceParent);
    if (m->data(sev, MessageLogModel::SeverityRole).toInt() > maxSeverity_)
        return false;
    if (text_.isEmpty())
        return true;
    for (int col : {MessageLogModel::ColText, MessageLogModel::ColSource, MessageLogModel::ColSeverity})
        if (m->data(m->index(sourceRow, col, sourceParent)).toString().contains(text_, Qt::CaseInsensitive))
            return true;
    return false;
}

QVariant MessageFilterProxy::data(const QModelIndex& index, int role) const
{
    if (role == Qt::DecorationRole && index.column() == MessageLogModel::ColSeverity) {
        const int sev = std::clamp(QSortFilterProxyModel::data(index, MessageLogModel::SeverityRole).toInt(), 0, 7);
        return icons_[static_cast<std::size_t>(sev)];
    }
    if (role == Qt::FontRole && QSortFilterProxyModel::data(index, MessageLogModel::ImportantRole).toBool()) {
        QFont f;
        f.setBold(true);
        return f;
    }
    return QSortFilterProxyModel::data(index, role);
}

namespace {
/// The detail's lines are as many as its place holds, not as its text would like: a word-wrapped
/// label asks a scroll area for its whole text's height, and the Messages dock then scrolled
/// (its newest rows below the window's edge at 768 px).
class DetailLabel : public QLabel {
public:
    using QLabel::QLabel;
    bool hasHeightForWidth() const override { return false; }
};
} // namespace

MessagesPanel::MessagesPanel(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("messagesPanel"));
    setAutoFillBackground(true);
    clock_.start();
    model_ = new MessageLogModel(this);
    proxy_ = new MessageFilterProxy(this);
    proxy_->setSourceModel(model_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(4);

    auto* filters = new QHBoxLayout;
    severityBox_ = new QComboBox(this);
    severityBox_->setObjectName(QStringLiteral("severityFilter"));
    severityBox_->setToolTip(tr("Show messages of this severity and more severe ones"));
    for (int s = 7; s >= 0; --s)
        severityBox_->addItem(severityIcon(s, 16), s == 7 ? tr("All") : tr("%1 and worse").arg(severityName(s)), s);
    // Not as wide as its longest item ("Emergency and worse"): the filters' row fits a 340 px dock.
    severityBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    severityBox_->setMinimumContentsLength(10);
    filters->addWidget(severityBox_);
    textBox_ = new QLineEdit(this);
    textBox_->setObjectName(QStringLiteral("textFilter"));
    textBox_->setPlaceholderText(tr("Filter text"));
    textBox_->setClearButtonEnabled(true);
    textBox_->setToolTip(tr("Show only messages containing this text"));
    filters->addWidget(textBox_, 1);
    layout->addLayout(filters);

    // The buttons share the filters' row: a row of their own (with the badge) took one of the
    // two or three message rows a 768 px screen's dock shows.
    // Reading back stops the list following new messages; this says that some came, and goes
    // back to them (the audit's list sat two minutes behind without a hint).
    newestButton_ = new QPushButton(this);
    newestButton_->setObjectName(QStringLiteral("showNewestMessages"));
    newestButton_->setToolTip(tr("Messages came while you read back: scroll to the newest and follow new ones again"));
    newestButton_->setVisible(false);
    filters->addWidget(newestButton_);
    // The unseen count is on this button (and the dock's title): a badge of its own took a row,
    // then too much of the filters' row in a narrow dock.
    ackButton_ = new QPushButton(tr("Mark all seen"), this);
    ackButton_->setObjectName(QStringLiteral("acknowledgeMessages"));
    ackButton_->setToolTip(tr("Important messages (warnings and worse) count as not seen until their row has been on screen "
                              "for a second: this counts them all as seen"));
    ackButton_->setEnabled(false);
    filters->addWidget(ackButton_);

    view_ = new QTreeView(this);
    view_->setObjectName(QStringLiteral("messagesView"));
    view_->setModel(proxy_);
    view_->setRootIsDecorated(false);
    view_->setUniformRowHeights(true);
    view_->setAlternatingRowColors(true);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setIconSize(QSize(18, 18));
    view_->setTextElideMode(Qt::ElideRight); // the full text is in the row's tooltip
    view_->header()->setStretchLastSection(true);
    view_->header()->setSectionResizeMode(MessageLogModel::ColTime, QHeaderView::ResizeToContents);
    view_->header()->setSectionResizeMode(MessageLogModel::ColSeverity, QHeaderView::ResizeToContents);
    view_->header()->setSectionResizeMode(MessageLogModel::ColSource, QHeaderView::ResizeToContents);
    // Its header and two rows at least; it scrolls to its newest row itself.
    const int row = std::max(view_->iconSize().height(), view_->fontMetrics().height()) + 4;
    view_->setMinimumHeight(view_->header()->sizeHint().height() + 2 * row + 2 * view_->frameWidth());
    body_ = new QBoxLayout(QBoxLayout::TopToBottom);
    body_->setSpacing(4);
    body_->addWidget(view_, 1);
    layout->addLayout(body_, 1);

    // A narrow dock elides long texts in the table: the chosen message (or the newest one)
    // is here, word-wrapped over the lines its place has, and whole in its tooltip.
    detail_ = new DetailLabel(this);
    detail_->setObjectName(QStringLiteral("messageDetail"));
    detail_->setWordWrap(true);
    detail_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    detail_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    detail_->setFrameShape(QFrame::StyledPanel);
    detail_->setMinimumHeight(detail_->fontMetrics().height() * 2 + 8);
    body_->addWidget(detail_);
    connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this] { showDetail(); });
    connect(newestButton_, &QPushButton::clicked, this, [this] {
        following_ = true;
        view_->scrollToBottom();
        newBelow_ = 0;
        newestButton_->setVisible(false);
    });
    // Following is the operator's choice, made by scrolling. The bottom also moves without it:
    // the list lays appended rows out later, and a list made shorter shows fewer rows (the
    // unseen badge's row left it behind, "17 new below"). Following keeps up with the range.
    connect(view_->verticalScrollBar(), &QScrollBar::rangeChanged, this, [this](int, int maximum) {
        if (following_)
            view_->verticalScrollBar()->setValue(maximum);
    });
    connect(view_->verticalScrollBar(), &QScrollBar::valueChanged, this, [this](int value) {
        following_ = value >= view_->verticalScrollBar()->maximum() - 2;
        if (following_ && newBelow_ > 0) {
            newBelow_ = 0;
            newestButton_->setVisible(false);
        }
    });

    seenTimer_ = new QTimer(this);
    seenTimer_->setInterval(kSeenCheck_ms);
    connect(seenTimer_, &QTimer::timeout, this, &MessagesPanel::checkSeen);

    connect(model_, &MessageLogModel::messageAppended, this, &MessagesPanel::onAppended);
    // A new filter (or a cleared list) shows its newest rows and follows again.
    const auto followAgain = [this] {
        following_ = true;
        newBelow_ = 0;
        newestButton_->setVisible(false);
        QTimer::singleShot(0, view_, &QTreeView::scrollToBottom);
        showDetail();
    };
    connect(severityBox_, &QComboBox::currentIndexChanged, this, [this, followAgain] {
        proxy_->setMaxSeverity(severityBox_->currentData().toInt());
        followAgain();
    });
    connect(textBox_, &QLineEdit::textChanged, this, [this, followAgain](const QString& text) {
        proxy_->setText(text);
        followAgain();
    });
    connect(ackButton_, &QPushButton::clicked, this, &MessagesPanel::acknowledgeAll);
    connect(proxy_, &QAbstractItemModel::modelReset, this, followAgain);
    connect(proxy_, &QAbstractItemModel::layoutChanged, this, [this] { showDetail(); });
    publishBadge();
    showDetail();
}

void MessagesPanel::addRobotStatusText(int severity, const QString& text)
{
    model_->append(severity, text, true);
}

void MessagesPanel::addStationEvent(int severity, const QString& text)
{
    model_->append(severity, text, false);
}

void MessagesPanel::onAppended(quint64 serial, int severity)
{
    // Follow the newest message while the operator is at the bottom (not reading back).
    const int row = model_->rowOfSerial(serial);
    const bool shown = row >= 0 && proxy_->mapFromSource(model_->index(row, 0)).isValid();
    if (following_) {
        QTimer::singleShot(0, view_, &QTreeView::scrollToBottom);
    } else if (shown) { // one the filter hides is not "new below"
        ++newBelow_;
        newestButton_->setText(tr("%n new below", nullptr, newBelow_));
        newestButton_->setVisible(true);
    }
    if (!view_->currentIndex().isValid())
        showDetail();
    if (isImportant(severity)) {
        unseen_.emplace(serial, -1);
        if (!seenTimer_->isActive())
            seenTimer_->start();
    }
    publishBadge();
}

void MessagesPanel::showDetail()
{
    QModelIndex idx = view_->currentIndex();
    if (!idx.isValid() && proxy_->rowCount() > 0)
        idx = proxy_->index(proxy_->rowCount() - 1, 0);
    if (!idx.isValid()) {
        detail_->setText(tr("No messages"));
        return;
    }
    const int row = proxy_->mapToSource(idx).row();
    const LogMessage& m = model_->message(row);
    detail_->setText(tr("%1 %2 (%3): %4")
                         .arg(m.stationTime.toLocalTime().toString(QStringLiteral("HH:mm:ss")), severityName(m.severity),
                              m.fromRobot ? tr("robot") : tr("station"), m.text));
    detail_->setToolTip(detail_->text());
}

void MessagesPanel::acknowledgeAll()
{
    unseen_.clear();
    seenTimer_->stop();
    publishBadge();
}

void MessagesPanel::clear()
{
    model_->clear();
    acknowledgeAll();
}

bool MessagesPanel::detailBesideList() const { return body_->direction() == QBoxLayout::LeftToRight; }

void MessagesPanel::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    const bool beside = width() >= kSideBySide_px;
    if (beside != detailBesideList()) {
        body_->setDirection(beside ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
        body_->setStretchFactor(view_, beside ? 2 : 1); // beside: the detail takes a third
        body_->setStretchFactor(detail_, beside ? 1 : 0);
    }
    // Beside the list: a third of the width, the list keeps the rest.
    const int detailWidth = beside ? width() / 3 : QWIDGETSIZE_MAX;
    if (detail_->maximumWidth() != detailWidth)
        detail_->setMaximumWidth(detailWidth);
}

void MessagesPanel::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (!unseen_.empty())
        seenTimer_->start();
}

void MessagesPanel::checkSeen()
{
    const qint64 now = clock_.elapsed();
    const bool panelShown = isVisible() && !visibleRegion().isEmpty() && !(window()->windowState() & Qt::WindowMinimized);
    const QRect viewport = view_->viewport()->rect();
    for (auto it = unseen_.begin(); it != unseen_.end();) {
        const int row = model_->rowOfSerial(it->first);
        if (row < 0) { // dropped at capacity: it can no longer be shown
            it = unseen_.erase(it);
            continue;
        }
        bool onScreen = false;
        if (panelShown) {
            const QModelIndex idx = proxy_->mapFromSource(model_->index(row, MessageLogModel::ColText));
            onScreen = idx.isValid() && viewport.intersects(view_->visualRect(idx));
        }
        if (!onScreen) {
            it->second = -1;
        } else if (it->second < 0) {
            it->second = now;
        } else if (now - it->second >= kSeenAfter_ms) {
            it = unseen_.erase(it);
            continue;
        }
        ++it;
    }
    if (unseen_.empty())
        seenTimer_->stop();
    publishBadge();
}

void MessagesPanel::publishBadge()
{
    const int n = unseenImportant();
    if (n == lastPublished_)
        return;
    lastPublished_ = n;
    ackButton_->setText(n > 0 ? tr("\u26A0 Mark %n seen", nullptr, n) : tr("Mark all seen"));
    ackButton_->setStyleSheet(n > 0 ? QStringLiteral("QPushButton { background: #fff3cd; color: black; border: 2px solid #b71c1c;"
                                                     " border-radius: 4px; padding: 2px 6px; font-weight: bold; }")
                                    : QString());
    ackButton_->setEnabled(n > 0);
    emit unseenImportantChanged(n);
}

} // namespace parkbot::ui::livemap
