#include "parkbot/ui/review/trials_filter_proxy.hpp"

#include "parkbot/ui/review/trials_table_model.hpp"

#include <QDateTime>
#include <QTimeZone>

namespace parkbot::ui::review {

TrialsFilterProxy::TrialsFilterProxy(QObject* parent)
    : QSortFilterProxyModel(parent)
{
    setSortRole(TrialsTableModel::SortKeyRole);
    setDynamicSortFilter(true);
}

void TrialsFilterProxy::setFieldFilter(const QString& field)
{
    if (field == field_)
        return;
    field_ = field;
    refilter();
}

void TrialsFilterProxy::setRobotFilter(const QString& robot)
{
    if (robot == robot_)
        return;
    robot_ = robot;
    refilter();
}

void TrialsFilterProxy::setOutcomeFilter(const QString& outcome)
{
    if (outcome == outcome_)
        return;
    outcome_ = outcome;
    refilter();
}

void TrialsFilterProxy::setDateRange(const QDate& from, const QDate& to)
{
    if (from == from_ && to == to_)
        return;
    from_ = from;
    to_ = to;
    refilter();
}

void TrialsFilterProxy::clearFilters()
{
    field_.clear();
    robot_.clear();
    outcome_.clear();
    from_ = {};
    to_ = {};
    refilter();
}

void TrialsFilterProxy::refilter()
{
    // Qt 6.4: invalidateFilter() is the way to re-run filterAcceptsRow (beginFilterChange came in 6.9).
    invalidateFilter();
}

bool TrialsFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const auto* model = qobject_cast<const TrialsTableModel*>(sourceModel());
    if (!model)
        return true;
    const records::TrialRow* t = model->trialAt(sourceRow);
    if (!t || sourceParent.isValid())
        return false;
    const auto differs = [](const QString& filter, const std::string& value) {
        return !filter.isEmpty() && QString::compare(filter, QString::fromStdString(value), Qt::CaseInsensitive) != 0;
    };
    if (differs(field_, t->fieldName) || differs(robot_, t->robotName))
        return false;
    if (!outcome_.isEmpty()) {
        const std::string word = t->outcome.empty() ? std::string("recording") : t->outcome;
        if (differs(outcome_, word))
            return false;
    }
    if (from_.isValid() || to_.isValid()) {
        const auto us = TrialsTableModel::startedMicros(*t);
        if (!us)
            return false; // a start that does not parse is in no date range
        const QDate local = QDateTime::fromMSecsSinceEpoch(*us / 1000, QTimeZone::utc()).toLocalTime().date();
        if ((from_.isValid() && local < from_) || (to_.isValid() && local > to_))
            return false;
    }
    return true;
}

} // namespace parkbot::ui::review
