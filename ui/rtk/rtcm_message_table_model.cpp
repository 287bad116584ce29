#include "parkbot/ui/rtk/rtcm_message_table_model.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QBrush>
#include <QColor>

#include <algorithm>

namespace parkbot::ui::rtk {

QString rtcmMessageName(int type)
{
    switch (type) {
    case 1001: case 1002: return RtcmMessageTableModel::tr("GPS L1 observations");
    case 1003: case 1004: return RtcmMessageTableModel::tr("GPS L1/L2 observations");
    case 1005: return RtcmMessageTableModel::tr("Station position");
    case 1006: return RtcmMessageTableModel::tr("Station position + height");
    case 1007: case 1008: return RtcmMessageTableModel::tr("Antenna description");
    case 1009: case 1010: return RtcmMessageTableModel::tr("GLONASS L1 observations");
    case 1011: case 1012: return RtcmMessageTableModel::tr("GLONASS L1/L2 observations");
    case 1013: return RtcmMessageTableModel::tr("System parameters");
    case 1019: return RtcmMessageTableModel::tr("GPS ephemeris");
    case 1020: return RtcmMessageTableModel::tr("GLONASS ephemeris");
    case 1033: return RtcmMessageTableModel::tr("Receiver and antenna");
    case 1042: return RtcmMessageTableModel::tr("BeiDou ephemeris");
    case 1044: return RtcmMessageTableModel::tr("QZSS ephemeris");
    case 1045: case 1046: return RtcmMessageTableModel::tr("Galileo ephemeris");
    case 1230: return RtcmMessageTableModel::tr("GLONASS code-phase biases");
    default: break;
    }
    const struct { int first; const char* system; } msm[] = {
        {1071, "GPS"}, {1081, "GLONASS"}, {1091, "Galileo"}, {1101, "SBAS"}, {1111, "QZSS"}, {1121, "BeiDou"}};
    for (const auto& m : msm)
        if (type >= m.first && type <= m.first + 6)
            return RtcmMessageTableModel::tr("%1 MSM%2").arg(QLatin1String(m.system)).arg(type - m.first + 1);
    if (type >= 4001 && type <= 4095)
        return RtcmMessageTableModel::tr("Proprietary");
    return RtcmMessageTableModel::tr("Other");
}

RtcmMessageTableModel::RtcmMessageTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int RtcmMessageTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int RtcmMessageTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

void RtcmMessageTableModel::clear()
{
    if (rows_.empty())
        return;
    beginResetModel();
    rows_.clear();
    endResetModel();
}

void RtcmMessageTableModel::setRows(const std::vector<gnss::RtcmMessageRow>& incoming)
{
    std::vector<gnss::RtcmMessageRow> sorted = incoming;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.type < b.type; });
    // Types only come and stay while a session runs: insert the new ones where they sort.
    for (const auto& r : sorted) {
        const auto at = std::lower_bound(rows_.begin(), rows_.end(), r.type, [](const auto& row, int t) { return row.type < t; });
        if (at != rows_.end() && at->type == r.type)
            continue;
        const int pos = static_cast<int>(at - rows_.begin());
        beginInsertRows({}, pos, pos);
        rows_.insert(rows_.begin() + pos, r);
        endInsertRows();
    }
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const auto it = std::find_if(sorted.begin(), sorted.end(), [&](const auto& r) { return r.type == rows_[i].type; });
        if (it == sorted.end())
            continue;
        const gnss::RtcmMessageRow& r = *it;
        const bool same = r.count == rows_[i].count && r.rate_hz == rows_[i].rate_hz && r.age_s == rows_[i].age_s
                       && r.crcErrors == rows_[i].crcErrors;
        if (same)
            continue;
        rows_[i] = r;
        const int row = static_cast<int>(i);
        emit dataChanged(index(row, Count), index(row, CrcErrors));
    }
}

QVariant RtcmMessageTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount)
        return {};
    const gnss::RtcmMessageRow& r = rows_[static_cast<std::size_t>(index.row())];
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Message: return QStringLiteral("%1  %2").arg(r.type).arg(rtcmMessageName(r.type));
        case Count: return QString::number(r.count);
        case Rate: return decimal(r.rate_hz, 1);
        case Age: return r.age_s ? decimal(*r.age_s, 1) : tr("never");
        case CrcErrors: return QString::number(r.crcErrors);
        }
    } else if (role == Qt::UserRole) { // raw values for sorting and tests
        switch (index.column()) {
        case Message: return r.type;
        case Count: return static_cast<qulonglong>(r.count);
        case Rate: return r.rate_hz;
        case Age: return r.age_s ? QVariant(*r.age_s) : QVariant();
        case CrcErrors: return static_cast<qulonglong>(r.crcErrors);
        }
    } else if (role == Qt::TextAlignmentRole) {
        return index.column() == Message ? QVariant(Qt::AlignLeft | Qt::AlignVCenter) : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    } else if (role == Qt::ToolTipRole) {
        return tr("RTCM %1 (%2): %3 received, %4 with a bad CRC").arg(r.type).arg(rtcmMessageName(r.type)).arg(r.count).arg(r.crcErrors);
    } else if (role == Qt::BackgroundRole && index.column() == CrcErrors && r.crcErrors > 0) {
        return QBrush(QColor(0xff, 0xe0, 0xb2)); // the number itself says it; the tint draws the eye
    }
    return {};
}

QVariant RtcmMessageTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Message: return tr("Message");
    case Count: return tr("Count");
    case Rate: return tr("Rate (Hz)");
    case Age: return tr("Last (s ago)");
    case CrcErrors: return tr("CRC errors");
    }
    return {};
}

} // namespace parkbot::ui::rtk
