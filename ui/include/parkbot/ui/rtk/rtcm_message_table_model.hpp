#pragma once
// The RTK panel's per-message table (QtCore): one row per RTCM 3 message type, sorted by type,
// with its count, rate (Hz), age of the last one (s) and CRC errors. setRows() updates in place
// (inserts new types, changes the cells that changed), so a view keeps its selection.

#include "parkbot/comms/gnss/rtk_corrections_session.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace parkbot::ui::rtk {

class RtcmMessageTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Message, Count, Rate, Age, CrcErrors, ColumnCount };

    explicit RtcmMessageTableModel(QObject* parent = nullptr);

    void setRows(const std::vector<gnss::RtcmMessageRow>& rows);
    void clear();
    const std::vector<gnss::RtcmMessageRow>& rows() const { return rows_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<gnss::RtcmMessageRow> rows_; ///< sorted by type
};

/// What an RTCM 3 message number carries, in a few words ("GPS MSM7", "Station position").
QString rtcmMessageName(int type);

} // namespace parkbot::ui::rtk
