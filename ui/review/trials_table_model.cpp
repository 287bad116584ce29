#include "parkbot/ui/review/trials_table_model.hpp"

#include "parkbot/records/utc_time.hpp"

#include <QDateTime>
#include <QTimeZone>

#include <cmath>

namespace parkbot::ui::review {

namespace {

/// "90 %" for a Table IV stage; "-" without ground truth (the figure is nullopt).
QString figureText(const std::optional<double>& fraction)
{
    if (!fraction)
        return QStringLiteral("-");
    return QStringLiteral("%1 %").arg(std::lround(100.0 * *fraction));
}

} // namespace

TrialsTableModel::TrialsTableModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void TrialsTableModel::setTrials(std::vector<records::TrialRow> trials)
{
    beginResetModel();
    trials_ = std::move(trials);
    endResetModel();
}

const records::TrialRow* TrialsTableModel::trialAt(int row) const
{
    if (row < 0 || row >= static_cast<int>(trials_.size()))
        return nullptr;
    return &trials_[static_cast<std::size_t>(row)];
}

int TrialsTableModel::rowOf(records::TrialId id) const
{
    for (std::size_t i = 0; i < trials_.size(); ++i)
        if (trials_[i].id == id)
            return static_cast<int>(i);
    return -1;
}

QString TrialsTableModel::outcomeText(const std::string& outcome)
{
    if (outcome.empty())
        return tr("recording");
    if (outcome == "completed")
        return tr("completed");
    if (outcome == "aborted")
        return tr("aborted");
    if (outcome == "e-stopped")
        return tr("e-stopped");
    if (outcome == "failed")
        return tr("failed");
    if (outcome == "interrupted")
        return tr("interrupted");
    return QString::fromStdString(outcome);
}

QString TrialsTableModel::durationText(double seconds)
{
    const long long s = std::llround(std::max(0.0, seconds));
    const long long h = s / 3600, m = (s / 60) % 60, sec = s % 60;
    if (h > 0)
        return QStringLiteral("%1:%2:%3").arg(h).arg(m, 2, 10, QLatin1Char('0')).arg(sec, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1:%2").arg(m).arg(sec, 2, 10, QLatin1Char('0'));
}

std::optional<double> TrialsTableModel::duration_s(const records::TrialRow& t)
{
    if (t.duration_s && std::isfinite(*t.duration_s))
        return t.duration_s;
    if (t.endedUtc.empty())
        return std::nullopt;
    try {
        return double(records::microsFromIsoUtc(t.endedUtc) - records::microsFromIsoUtc(t.startedUtc)) / 1e6;
    } catch (...) {
        return std::nullopt; // a malformed time shows "-", the row still lists
    }
}

std::optional<qint64> TrialsTableModel::startedMicros(const records::TrialRow& t)
{
    try {
        return records::microsFromIsoUtc(t.startedUtc);
    } catch (...) {
        return std::nullopt;
    }
}

int TrialsTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(trials_.size());
}

int TrialsTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant TrialsTableModel::display(const records::TrialRow& t, int column) const
{
    const records::TableIv& f = t.figures;
    switch (column) {
    case Id:
        return QString::number(t.id);
    case Field:
        return t.fieldName.empty() ? tr("(no field)") : QString::fromStdString(t.fieldName);
    case Robot:
        return t.robotName.empty() ? tr("(unknown)") : QString::fromStdString(t.robotName);
    case Started: {
        const auto us = startedMicros(t);
        if (!us)
            return QString::fromStdString(t.startedUtc);
        return QDateTime::fromMSecsSinceEpoch(*us / 1000, QTimeZone::utc()).toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    }
    case Duration: {
        const auto d = duration_s(t);
        return d ? durationText(*d) : QStringLiteral("-");
    }
    case Outcome:
        return outcomeText(t.outcome);
    case Navigation:
        return figureText(f.navigation);
    case Detection:
        return figureText(f.detection);
    case Pickup:
        return figureText(f.pickup);
    case Total:
        return figureText(f.total);
    }
    return {};
}

QVariant TrialsTableModel::sortKey(const records::TrialRow& t, int column) const
{
    // Missing figures sort below every real one (-1), unknown durations likewise.
    const auto figure = [](const std::optional<double>& v) { return v ? *v : -1.0; };
    switch (column) {
    case Id:
        return QVariant::fromValue<qint64>(t.id);
    case Field:
        return QString::fromStdString(t.fieldName).toLower();
    case Robot:
        return QString::fromStdString(t.robotName).toLower();
    case Started:
        return QVariant::fromValue<qint64>(startedMicros(t).value_or(0));
    case Duration:
        return duration_s(t).value_or(-1.0);
    case Outcome:
        return outcomeText(t.outcome).toLower();
    case Navigation:
        return figure(t.figures.navigation);
    case Detection:
        return figure(t.figures.detection);
    case Pickup:
        return figure(t.figures.pickup);
    case Total:
        return figure(t.figures.total);
    }
    return {};
}

QString TrialsTableModel::figureTip(const records::TableIv& f, int column)
{
    switch (column) {
    case Navigation: return tr("%1 of %2 items driven over").arg(f.drivenOver).arg(f.items);
    case Detection: return tr("%1 of %2 items driven over were detected").arg(f.detected).arg(f.drivenOver);
    case Pickup: return tr("%1 of %2 detected items were picked").arg(f.pickedOfDetected).arg(f.detected);
    case Total:
        return tr("%1 of %2 items picked; %3 removed outside the chain").arg(f.pickedOfDetected).arg(f.items).arg(f.removedOutsideChain);
    default: return {};
    }
}

QVariant TrialsTableModel::data(const QModelIndex& index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const records::TrialRow& t = trials_[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        return display(t, index.column());
    case SortKeyRole:
        return sortKey(t, index.column());
    case TrialIdRole:
        return QVariant::fromValue<qint64>(t.id);
    case OutcomeRole:
        return QString::fromStdString(t.outcome);
    case StartedUtcRole: {
        const auto us = startedMicros(t);
        return us ? QVariant::fromValue<qint64>(*us) : QVariant();
    }
    case Qt::TextAlignmentRole:
        if (index.column() == Id || index.column() == Duration || index.column() >= Navigation)
            return QVariant::fromValue<int>(Qt::AlignRight | Qt::AlignVCenter);
        return QVariant::fromValue<int>(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::ToolTipRole:
        if (index.column() == Started)
            return tr("Started %1 UTC").arg(QString::fromStdString(t.startedUtc));
        if (index.column() == Outcome && !t.error.empty())
            return QString::fromStdString(t.error);
        if (index.column() >= Navigation && !t.figures.navigation)
            return tr("No ground truth recorded for this trial");
        if (index.column() >= Navigation)
            return figureTip(t.figures, index.column());
        return {};
    default:
        return {};
    }
}

QVariant TrialsTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= ColumnCount)
        return QAbstractTableModel::headerData(section, orientation, role);
    if (role == Qt::DisplayRole) {
        switch (section) {
        case Id: return tr("Id");
        case Field: return tr("Field");
        case Robot: return tr("Robot");
        case Started: return tr("Started");
        case Duration: return tr("Duration");
        case Outcome: return tr("Outcome");
        case Navigation: return tr("Nav.");
        case Detection: return tr("Det.");
        case Pickup: return tr("Pick");
        case Total: return tr("Total");
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Started: return tr("Local time the trial started");
        case Duration: return tr("Robot time from arming to the end (h:mm:ss)");
        case Navigation: return tr("Table IV navigation: items driven over of items placed");
        case Detection: return tr("Table IV detection: items detected of items driven over");
        case Pickup: return tr("Table IV pickup: items picked of items detected");
        case Total: return tr("Table IV: items picked of items placed");
        default: return {};
        }
    }
    return {};
}

} // namespace parkbot::ui::review
