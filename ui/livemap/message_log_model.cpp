#include "parkbot/ui/livemap/message_log_model.hpp"

#include <algorithm>

namespace parkbot::ui::livemap {

QString severityName(int severity)
{
    switch (severity) {
    case 0: return MessageLogModel::tr("EMERGENCY");
    case 1: return MessageLogModel::tr("ALERT");
    case 2: return MessageLogModel::tr("CRITICAL");
    case 3: return MessageLogModel::tr("ERROR");
    case 4: return MessageLogModel::tr("WARNING");
    case 5: return MessageLogModel::tr("NOTICE");
    case 6: return MessageLogModel::tr("INFO");
    case 7: return MessageLogModel::tr("DEBUG");
    }
    return MessageLogModel::tr("UNKNOWN");
}

MessageLogModel::MessageLogModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void MessageLogModel::setCapacity(int rows)
{
    capacity_ = std::max(1, rows);
    if (static_cast<int>(rows_.size()) > capacity_)
        dropOldest(static_cast<int>(rows_.size()) - capacity_);
}

void MessageLogModel::dropOldest(int n)
{
    if (n <= 0)
        return;
    beginRemoveRows({}, 0, n - 1);
    rows_.erase(rows_.begin(), rows_.begin() + n);
    dropped_ += static_cast<quint64>(n);
    endRemoveRows();
}

quint64 MessageLogModel::append(int severity, const QString& text, bool fromRobot, const QDateTime& stationTime)
{
    LogMessage m;
    m.serial = nextSerial_++;
    m.stationTime = stationTime;
    m.fromRobot = fromRobot;
    if (severity < 0 || severity > 7) {
        m.severity = static_cast<int>(Severity::Warning);
        m.text = tr("[severity %1 is not a MAVLink severity] %2").arg(severity).arg(text);
    } else {
        m.severity = severity;
        m.text = text;
    }
    if (static_cast<int>(rows_.size()) >= capacity_)
        dropOldest(static_cast<int>(rows_.size()) - capacity_ + 1);
    const int row = static_cast<int>(rows_.size());
    beginInsertRows({}, row, row);
    rows_.push_back(std::move(m));
    endInsertRows();
    emit messageAppended(rows_.back().serial, rows_.back().severity);
    return rows_.back().serial;
}

void MessageLogModel::clear()
{
    beginResetModel();
    rows_.clear();
    dropped_ = 0;
    endResetModel();
}

int MessageLogModel::rowOfSerial(quint64 serial) const
{
    if (rows_.empty() || serial < rows_.front().serial || serial > rows_.back().serial)
        return -1;
    // Serials are consecutive within the kept rows (only the oldest are ever dropped).
    return static_cast<int>(serial - rows_.front().serial);
}

int MessageLogModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int MessageLogModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MessageLogModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() < 0 || index.row() >= rowCount() || index.column() < 0 || index.column() >= ColumnCount)
        return {};
    const LogMessage& m = rows_[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case ColTime: return m.stationTime.toLocalTime().toString(QStringLiteral("HH:mm:ss"));
        case ColSeverity: return severityName(m.severity);
        case ColSource: return m.fromRobot ? tr("robot") : tr("station");
        case ColText: return m.text;
        }
        return {};
    case Qt::ToolTipRole:
        return tr("%1 %2 from the %3: %4")
            .arg(m.stationTime.toLocalTime().toString(Qt::ISODate), severityName(m.severity), m.fromRobot ? tr("robot") : tr("station"), m.text);
    case SeverityRole: return m.severity;
    case SerialRole: return m.serial;
    case FromRobotRole: return m.fromRobot;
    case ImportantRole: return isImportant(m.severity);
    }
    return {};
}

QVariant MessageLogModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case ColTime: return tr("Time");
    case ColSeverity: return tr("Severity");
    case ColSource: return tr("Source");
    case ColText: return tr("Message");
    }
    return {};
}

} // namespace parkbot::ui::livemap
