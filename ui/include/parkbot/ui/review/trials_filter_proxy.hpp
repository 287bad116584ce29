#pragma once
// Filters and sorts the trials table (TrialsTableModel) for the review window: by field, robot
// and outcome (exact, case-insensitive; empty: any) and by the local date the trial started
// (inclusive range; an invalid QDate leaves that end open). Sorting goes by the model's
// SortKeyRole, so numbers and times sort by value. QtCore only.

#include <QDate>
#include <QSortFilterProxyModel>
#include <QString>

namespace parkbot::ui::review {

class TrialsFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit TrialsFilterProxy(QObject* parent = nullptr);

    QString fieldFilter() const { return field_; }
    QString robotFilter() const { return robot_; }
    /// The stored outcome word (completed, aborted, e-stopped, failed, interrupted); "recording"
    /// matches trials still being recorded.
    QString outcomeFilter() const { return outcome_; }
    QDate fromDate() const { return from_; }
    QDate toDate() const { return to_; }

public slots:
    void setFieldFilter(const QString& field);
    void setRobotFilter(const QString& robot);
    void setOutcomeFilter(const QString& outcome);
    /// Local dates, inclusive; QDate() for an open end.
    void setDateRange(const QDate& from, const QDate& to);
    void clearFilters();

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    void refilter();

    QString field_, robot_, outcome_;
    QDate from_, to_;
};

} // namespace parkbot::ui::review
