#pragma once
// The draft's problems as a table: severity, the ring and vertex they name, the message.
// Follows the draft (reset on every check). QtCore only: the panel adds the icons.

#include "parkbot/ui/models/field_draft.hpp"

#include <QAbstractTableModel>
#include <QPointer>

namespace parkbot::ui::models {

class ProblemListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { SeverityColumn, LocationColumn, MessageColumn, ColumnCount };
    enum Role {
        SeverityRole = Qt::UserRole + 1, ///< int(parkbot::Severity)
        CodeRole,                        ///< QString, the core's stable code
        HasSpotRole,                     ///< bool: the problem has a spot to show on the map
    };

    explicit ProblemListModel(FieldDraft* draft, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The problem of a row (nullptr when out of range).
    const DraftProblem* problem(int row) const;

    /// "Error" / "Warning" / "Note" (translated).
    static QString severityText(Severity s);
    /// "Boundary, vertex 3" / "Obstacle 1 'oak', edge 0-1 crosses edge 2-3" / "Field".
    static QString locationText(const FieldDraft& draft, const DraftProblem& p);

private:
    QPointer<FieldDraft> draft_;
    std::vector<DraftProblem> rows_; // a copy, so rows stay stable between resets
};

} // namespace parkbot::ui::models
