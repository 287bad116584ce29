#include "parkbot/ui/models/problem_list_model.hpp"

namespace parkbot::ui::models {

ProblemListModel::ProblemListModel(FieldDraft* draft, QObject* parent)
    : QAbstractTableModel(parent)
    , draft_(draft)
{
    rows_ = draft->problems();
    connect(draft, &FieldDraft::problemsChanged, this, [this] {
        beginResetModel();
        rows_ = draft_ ? draft_->problems() : std::vector<DraftProblem>{};
        endResetModel();
    });
}

int ProblemListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ProblemListModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

const DraftProblem* ProblemListModel::problem(int row) const
{
    return row >= 0 && row < static_cast<int>(rows_.size()) ? &rows_[static_cast<std::size_t>(row)] : nullptr;
}

QString ProblemListModel::severityText(Severity s)
{
    switch (s) {
    case Severity::Error: return tr("Error");
    case Severity::Warning: return tr("Warning");
    case Severity::Info: return tr("Note");
    }
    return tr("Error");
}

QString ProblemListModel::locationText(const FieldDraft& draft, const DraftProblem& p)
{
    QString text = p.ring ? draft.ringLabel(*p.ring) : tr("Field");
    if (p.edge && p.otherEdge && p.ring) {
        const int n = static_cast<int>(draft.ring(*p.ring).size());
        const auto next = [n](int v) { return n > 0 ? (v + 1) % n : v + 1; };
        text += tr(", edge %1-%2 crosses edge %3-%4").arg(*p.edge).arg(next(*p.edge)).arg(*p.otherEdge).arg(next(*p.otherEdge));
    } else if (p.vertex) {
        text += tr(", vertex %1").arg(*p.vertex);
    }
    return text;
}

QVariant ProblemListModel::data(const QModelIndex& index, int role) const
{
    const DraftProblem* p = index.isValid() ? problem(index.row()) : nullptr;
    if (!p)
        return {};
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case SeverityColumn: return severityText(p->problem.severity);
        case LocationColumn: return draft_ ? locationText(*draft_, *p) : QString();
        case MessageColumn: return QString::fromStdString(p->problem.message);
        }
        return {};
    case Qt::ToolTipRole: {
        QString tip = severityText(p->problem.severity) + QStringLiteral(": ")
            + QString::fromStdString(p->problem.message) + QStringLiteral(" [") + QString::fromStdString(p->problem.code)
            + QStringLiteral("]");
        if (p->at_m)
            tip += QLatin1Char('\n') + tr("Click to show it on the map.");
        return tip;
    }
    case SeverityRole: return static_cast<int>(p->problem.severity);
    case CodeRole: return QString::fromStdString(p->problem.code);
    case HasSpotRole: return p->at_m.has_value() || p->ring.has_value();
    }
    return {};
}

QVariant ProblemListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case SeverityColumn: return tr("Severity");
    case LocationColumn: return tr("Where");
    case MessageColumn: return tr("Problem");
    }
    return {};
}

} // namespace parkbot::ui::models
