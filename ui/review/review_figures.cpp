#include "parkbot/ui/review/review_figures.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QCoreApplication>

#include <cmath>

namespace parkbot::ui::review {

/// The translation context of these texts. Called by its own name, never an alias: lupdate
/// does not follow a `using` and would file the strings under an empty context.
class ReviewFiguresText {
    Q_DECLARE_TR_FUNCTIONS(parkbot::ui::review::ReviewFiguresText)
};

namespace {

bool hasRecordedFigures(const records::TableIv& f)
{
    return f.items > 0 || f.navigation.has_value() || f.total.has_value();
}
} // namespace

ReviewFigures reviewFiguresOf(const records::TrialRow& trial, const std::vector<records::GroundTruthRow>& truth)
{
    ReviewFigures r;
    for (const records::GroundTruthRow& g : truth) // time order: the last operator row is the current one
        if (g.source == "operator")
            r.operatorTruth = g;
    if (r.operatorTruth) {
        r.figures = records::tableIvFromTruth(*r.operatorTruth);
        r.source = FiguresSource::Operator;
    } else if (hasRecordedFigures(trial.figures)) {
        r.figures = trial.figures;
        r.source = FiguresSource::Recorded;
    }
    return r;
}

QStringList validateOperatorTruth(const records::GroundTruthRow& t, const std::vector<records::GroundTruthItemRow>& items)
{
    QStringList problems;
    const auto negative = [&](int v, const char* what) {
        if (v < 0)
            problems << ReviewFiguresText::tr("%1 cannot be negative (%2).").arg(ReviewFiguresText::tr(what)).arg(v);
    };
    negative(t.itemsTotal, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Items placed"));
    negative(t.itemsCollected, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Items collected"));
    negative(t.drivenOver, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Driven over"));
    negative(t.detected, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Detected"));
    negative(t.pickedOfDetected, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Picked of detected"));
    negative(t.falseDetections, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "False detections"));
    negative(t.distractorsPicked, QT_TRANSLATE_NOOP("parkbot::ui::review::ReviewFiguresText", "Distractors picked"));
    if (t.itemsTotal <= 0)
        problems << ReviewFiguresText::tr("Enter how many items were placed on the field (at least 1).");
    if (t.drivenOver > t.itemsTotal)
        problems << ReviewFiguresText::tr("Driven over (%1) cannot exceed the items placed (%2).").arg(t.drivenOver).arg(t.itemsTotal);
    if (t.detected > t.drivenOver)
        problems << ReviewFiguresText::tr("Detected (%1) cannot exceed driven over (%2): an item is detected only when the robot drove over it.")
                        .arg(t.detected)
                        .arg(t.drivenOver);
    if (t.pickedOfDetected > t.detected)
        problems << ReviewFiguresText::tr("Picked of detected (%1) cannot exceed detected (%2).").arg(t.pickedOfDetected).arg(t.detected);
    if (t.itemsCollected > t.itemsTotal)
        problems << ReviewFiguresText::tr("Items collected (%1) cannot exceed the items placed (%2).").arg(t.itemsCollected).arg(t.itemsTotal);
    if (t.pickedOfDetected > t.itemsCollected)
        problems << ReviewFiguresText::tr("Picked of detected (%1) cannot exceed the items collected (%2).").arg(t.pickedOfDetected).arg(t.itemsCollected);
    if (!items.empty()) {
        int collected = 0;
        for (std::size_t i = 0; i < items.size(); ++i) {
            const records::GroundTruthItemRow& it = items[i];
            const int row = static_cast<int>(i) + 1;
            if (it.collected)
                ++collected;
            if (QString::fromStdString(it.kind).trimmed().isEmpty())
                problems << ReviewFiguresText::tr("Item %1: enter what it is (bottle, can, ...).").arg(row);
            if (it.lat_deg.has_value() != it.lon_deg.has_value())
                problems << ReviewFiguresText::tr("Item %1: give both latitude and longitude, or neither.").arg(row);
            if (it.lat_deg && !(std::abs(*it.lat_deg) <= 90.0))
                problems << ReviewFiguresText::tr("Item %1: latitude %2 is outside -90..90 degrees.").arg(row).arg(*it.lat_deg);
            if (it.lon_deg && !(std::abs(*it.lon_deg) <= 180.0))
                problems << ReviewFiguresText::tr("Item %1: longitude %2 is outside -180..180 degrees.").arg(row).arg(*it.lon_deg);
        }
        if (static_cast<int>(items.size()) != t.itemsTotal)
            problems << ReviewFiguresText::tr("The item list has %1 items but %2 were placed.").arg(items.size()).arg(t.itemsTotal);
        if (collected != t.itemsCollected)
            problems << ReviewFiguresText::tr("The item list marks %1 collected but the count says %2.").arg(collected).arg(t.itemsCollected);
    }
    return problems;
}

QString fractionText(int n, int d)
{
    if (d <= 0)
        return QStringLiteral("\u2013");
    return QStringLiteral("%1/%2").arg(n).arg(d);
}

QString percentText(const std::optional<double>& ratio)
{
    if (!ratio || !std::isfinite(*ratio))
        return QStringLiteral("\u2013");
    return ReviewFiguresText::tr("%1 %").arg(decimal(100.0 * *ratio, 0));
}

QString durationText(const std::optional<double>& seconds)
{
    if (!seconds || !std::isfinite(*seconds) || *seconds < 0)
        return QStringLiteral("\u2013");
    const double s = std::round(*seconds * 10.0) / 10.0; // so 59.98 s reads 1 min 00.0 s, not 60.0 s
    if (s < 60.0)
        return ReviewFiguresText::tr("%1 s").arg(decimal(s, 1));
    const long long whole = static_cast<long long>(s);
    const long long h = whole / 3600, m = (whole / 60) % 60;
    const double rest = s - double(h * 3600 + m * 60);
    if (h == 0)
        return ReviewFiguresText::tr("%1 min %2 s").arg(m).arg(decimal(rest, 1).rightJustified(4, QLatin1Char('0')));
    return ReviewFiguresText::tr("%1 h %2 min %3 s").arg(h).arg(m, 2, 10, QLatin1Char('0')).arg(static_cast<int>(rest), 2, 10, QLatin1Char('0'));
}

QString figuresSourceText(FiguresSource source)
{
    switch (source) {
    case FiguresSource::None:
        return ReviewFiguresText::tr("No ground truth: enter the operator's count below.");
    case FiguresSource::Recorded:
        return ReviewFiguresText::tr("Figures recorded at the end of the trial (the simulation's truth or the trial's summary).");
    case FiguresSource::Operator:
        return ReviewFiguresText::tr("Figures from the operator's count entered after the trial.");
    }
    return {};
}

} // namespace parkbot::ui::review
