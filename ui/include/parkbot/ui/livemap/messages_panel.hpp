#pragma once
// The messages panel: the robot's STATUSTEXT and the station's own events, newest at the
// bottom, each with a severity icon (its own shape per group) AND its name, filterable by
// severity and by text. Important messages (<= warning) count as unseen, on the
// "Mark all seen" button and the dock's title (unseenImportantChanged), until the operator has seen them: the row
// was on screen in the visible panel for kSeenAfter_ms, or the operator pressed
// "Mark all seen". Bounded by the model's capacity (10 000 rows by default).

#include "parkbot/ui/livemap/message_log_model.hpp"

#include <QElapsedTimer>
#include <QIcon>
#include <QSortFilterProxyModel>
#include <QWidget>

#include <array>
#include <map>

class QBoxLayout;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;
class QTreeView;

namespace parkbot::ui::livemap {

/// The severity's icon: octagon (emergency..critical), circle with a cross (error),
/// triangle (warning), round "i" (notice, info), small square (debug).
QIcon severityIcon(int severity, int px = 20);

/// Shows rows with severity <= maxSeverity whose text (or source) contains the filter text;
/// adds the severity icon and bold type for important rows.
class MessageFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit MessageFilterProxy(QObject* parent = nullptr);
    int maxSeverity() const { return maxSeverity_; }
    void setMaxSeverity(int severity);
    QString text() const { return text_; }
    void setText(const QString& text);
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    int maxSeverity_ = 7;
    QString text_;
    std::array<QIcon, 8> icons_;
};

class MessagesPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kSeenAfter_ms = 1000;
    static constexpr int kSeenCheck_ms = 250;

    explicit MessagesPanel(QWidget* parent = nullptr);

    MessageLogModel* model() const { return model_; }
    MessageFilterProxy* proxy() const { return proxy_; }
    QTreeView* view() const { return view_; }
    QComboBox* severityFilter() const { return severityBox_; }
    QLineEdit* textFilter() const { return textBox_; }
    QPushButton* acknowledgeButton() const { return ackButton_; }
    /// "3 new below: show the newest", shown while the operator reads back and messages arrive.
    QPushButton* showNewestButton() const { return newestButton_; }
    /// The full text of the current message (or the newest shown), word-wrapped.
    QLabel* detailLabel() const { return detail_; }
    int unseenImportant() const { return static_cast<int>(unseen_.size()); }
    /// Wider than this the message detail stands beside the list, not under it: a 768 px
    /// screen's dock had room for the filters and two rows, and the newest ones were cut off.
    static constexpr int kSideBySide_px = 900;
    bool detailBesideList() const;

public slots:
    void addRobotStatusText(int severity, const QString& text);
    void addStationEvent(int severity, const QString& text);
    /// Every important message counts as seen.
    void acknowledgeAll();
    void clear();

signals:
    void unseenImportantChanged(int count);

protected:
    void showEvent(QShowEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void onAppended(quint64 serial, int severity);
    void checkSeen();
    void publishBadge();
    void showDetail();

    MessageLogModel* model_ = nullptr;
    MessageFilterProxy* proxy_ = nullptr;
    QTreeView* view_ = nullptr;
    QComboBox* severityBox_ = nullptr;
    QLineEdit* textBox_ = nullptr;
    QLabel* detail_ = nullptr;
    QBoxLayout* body_ = nullptr; ///< the list and the detail, one under or beside the other
    QPushButton* ackButton_ = nullptr;
    QPushButton* newestButton_ = nullptr;
    int newBelow_ = 0; ///< messages appended while the list was scrolled up
    bool following_ = true; ///< the list scrolls to each new message (the operator is not reading back)
    QTimer* seenTimer_ = nullptr;
    QElapsedTimer clock_;
    std::map<quint64, qint64> unseen_; ///< serial -> ms it has been on screen since, -1 not
    int lastPublished_ = -1;
};

} // namespace parkbot::ui::livemap
