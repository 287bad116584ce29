#pragma once
// The problems panel beside the map: the live check of the field being edited. A summary
// line (area, perimeter, error count; "ready to plan" when valid) over a table with one
// row per problem: severity as icon AND word, the ring and vertex it names, the message.
// Clicking a row (or Enter on it) shows the problem on the map. With no problem the table
// gives way to a line that says so, never an empty grid.

#include <QWidget>

class QLabel;
class QModelIndex;
class QTableView;

namespace parkbot::ui::models {
class ProblemListModel;
}

namespace parkbot::ui::tools {

class FieldEditorController;

class ProblemsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ProblemsPanel(FieldEditorController* controller, QWidget* parent = nullptr);

    QTableView* table() const { return table_; }
    /// The line shown instead of the table while there is no problem to list.
    QLabel* emptyNote() const { return emptyNote_; }
    models::ProblemListModel* model() const { return model_; }
    /// The summary line's text.
    QString summaryText() const;

signals:
    /// A row was picked: its index in the draft's problems.
    void problemActivated(int row);

private:
    static constexpr int kLocationWidth_px = 110; ///< the Where column; the Problem column takes the rest
    void updateSummary();
    void activate(const QModelIndex& index);

    FieldEditorController* controller_;
    models::ProblemListModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* summary_ = nullptr;
    QLabel* emptyNote_ = nullptr;
};

} // namespace parkbot::ui::tools
