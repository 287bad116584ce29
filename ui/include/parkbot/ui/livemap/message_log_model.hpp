#pragma once
// The messages of a run as an item model (QtCore only): the robot's STATUSTEXT and the
// station's own events, each with its MAVLink severity (0 emergency .. 7 debug), source,
// station time and text. Bounded: past capacity() rows the oldest are dropped, so a chatty
// robot cannot grow the station's memory. Rows are in arrival order (oldest first) and each
// has a serial number that never repeats, so views and badges can refer to a row across
// evictions.

#include <QAbstractTableModel>
#include <QDateTime>
#include <QString>

#include <deque>

namespace parkbot::ui::livemap {

/// MAV_SEVERITY.
enum class Severity : int { Emergency = 0, Alert = 1, Critical = 2, Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7 };

/// Severity 0..7 as its upper-case name ("WARNING"), translated.
QString severityName(int severity);
/// Important messages (<= warning) raise the badge until seen.
inline bool isImportant(int severity) { return severity <= static_cast<int>(Severity::Warning); }

struct LogMessage {
    quint64 serial = 0;
    QDateTime stationTime; ///< when the station received or raised it (UTC)
    int severity = static_cast<int>(Severity::Info); ///< 0..7
    bool fromRobot = false;
    QString text;
};

class MessageLogModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { ColTime, ColSeverity, ColSource, ColText, ColumnCount };
    enum Role { SeverityRole = Qt::UserRole + 1, SerialRole, FromRobotRole, ImportantRole };
    static constexpr int kDefaultCapacity = 10000;

    explicit MessageLogModel(QObject* parent = nullptr);

    int capacity() const { return capacity_; }
    /// At least 1; shrinking drops the oldest rows.
    void setCapacity(int rows);

    /// Appends a message; severity outside 0..7 is kept as a warning and the text says so
    /// (a broken sender should be noticed, not hidden). Returns its serial.
    quint64 append(int severity, const QString& text, bool fromRobot, const QDateTime& stationTime = QDateTime::currentDateTimeUtc());
    void clear();

    const LogMessage& message(int row) const { return rows_[static_cast<std::size_t>(row)]; }
    /// The row of a serial, or -1 when it was dropped (or never existed).
    int rowOfSerial(quint64 serial) const;
    /// Messages dropped at capacity since the last clear.
    quint64 droppedCount() const { return dropped_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

signals:
    /// Emitted after a row was added (also after evictions made room).
    void messageAppended(quint64 serial, int severity);

private:
    void dropOldest(int n);

    std::deque<LogMessage> rows_;
    int capacity_ = kDefaultCapacity;
    quint64 nextSerial_ = 1;
    quint64 dropped_ = 0;
};

} // namespace parkbot::ui::livemap
