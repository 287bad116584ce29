#pragma once
// The recorded trials as a table (QtCore only, no widgets): one row per records::TrialRow as
// TrialStore::listTrials returns it. Columns: id, field, robot, started (local time), duration,
// outcome (a word, never a colour alone), and the Table IV figures navigation / detection /
// pickup / total ("90 %", the counts in the tooltip, "-" without ground truth).
//
// Roles: DisplayRole text; SortKeyRole a numeric (or lower-case text) key per column, so
// sorting by started or by a percentage is by value, not by its text; TrialIdRole the id on
// every column; OutcomeRole the stored outcome word ("" while recording); StartedUtcRole the
// start as µs since the UNIX epoch (UTC), for date filters.

#include "parkbot/records/rows.hpp"

#include <QAbstractTableModel>

#include <optional>
#include <vector>

namespace parkbot::ui::review {

class TrialsTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Id, Field, Robot, Started, Duration, Outcome, Navigation, Detection, Pickup, Total, ColumnCount };
    enum Role {
        SortKeyRole = Qt::UserRole,
        TrialIdRole,
        OutcomeRole,
        StartedUtcRole,
    };

    explicit TrialsTableModel(QObject* parent = nullptr);

    /// Replaces every row (a model reset).
    void setTrials(std::vector<records::TrialRow> trials);
    const std::vector<records::TrialRow>& trials() const { return trials_; }
    /// The trial of a source row (nullptr outside the table).
    const records::TrialRow* trialAt(int row) const;
    /// The row of a trial id, -1 when not listed.
    int rowOf(records::TrialId id) const;

    /// The outcome as the table shows it: "completed", ... "recording" for an empty one (translated).
    static QString outcomeText(const std::string& outcome);
    /// Seconds as h:mm:ss (or m:ss under an hour).
    static QString durationText(double seconds);
    /// The trial's duration, s: the robot time when recorded, else ended - started; nullopt while unknown.
    static std::optional<double> duration_s(const records::TrialRow& t);
    /// started_utc as µs since the UNIX epoch; nullopt when the text does not parse.
    static std::optional<qint64> startedMicros(const records::TrialRow& t);

    /// "9 of 10 items driven over" and the like for a figure column.
    static QString figureTip(const records::TableIv& figures, int column);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    QVariant display(const records::TrialRow& t, int column) const;
    QVariant sortKey(const records::TrialRow& t, int column) const;

    std::vector<records::TrialRow> trials_;
};

} // namespace parkbot::ui::review
