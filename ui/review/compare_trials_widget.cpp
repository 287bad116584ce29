#include "parkbot/ui/review/compare_trials_widget.hpp"

#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/polyline_layer.hpp"
#include "parkbot/ui/map/polyline_lod.hpp"
#include "parkbot/ui/review/review_compare_markers.hpp"
#include "parkbot/ui/review/review_figures.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parkbot::ui::review {

struct CompareTrialsWidget::Loaded {
    records::TrialRow trial;
    ReviewFigures figures;
    records::TrialCounts counts;
    std::optional<std::pair<std::int64_t, std::int64_t>> span;
    double length_m = 0;
};

namespace {
const QString kDash = QStringLiteral("\u2013");

QString signedNumber(double v, int decimals, const QString& unit)
{
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals))
        return CompareTrialsWidget::tr("same");
    return (v > 0 ? QStringLiteral("+") : QStringLiteral("\u2212")) + decimal(std::abs(v), decimals) + unit;
}
} // namespace

CompareTrialsWidget::CompareTrialsWidget(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("compareTrialsWidget"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    title_ = new QLabel(this);
    title_->setObjectName(QStringLiteral("compareTitle"));
    QFont tf = font();
    tf.setBold(true);
    if (tf.pointSizeF() > 0)
        tf.setPointSizeF(tf.pointSizeF() * 1.2);
    title_->setFont(tf);
    title_->setWordWrap(true);
    layout->addWidget(title_);

    auto* split = new QSplitter(Qt::Vertical, this); // the table needs the width
    split->setChildrenCollapsible(false);
    table_ = new QTableWidget(0, ColumnCount, split);
    table_->setObjectName(QStringLiteral("compareTable"));
    table_->setHorizontalHeaderLabels({tr("What"), tr("A"), tr("B"), tr("B \u2212 A")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setToolTip(tr("Both trials' facts and Table IV figures; the last column is B minus A"));
    rowKeys_ = {QStringLiteral("trial"),      QStringLiteral("field"),     QStringLiteral("robot"),      QStringLiteral("outcome"),
                QStringLiteral("started"),    QStringLiteral("duration"),  QStringLiteral("recorded"),   QStringLiteral("items"),
                QStringLiteral("navigation"), QStringLiteral("detection"), QStringLiteral("pickup"),     QStringLiteral("total"),
                QStringLiteral("outside"),    QStringLiteral("false"),     QStringLiteral("distractors"), QStringLiteral("detections"),
                QStringLiteral("poses"),      QStringLiteral("length"),    QStringLiteral("speed")};
    const QStringList names{tr("Trial"),
                            tr("Field"),
                            tr("Robot"),
                            tr("Outcome"),
                            tr("Started (UTC)"),
                            tr("Duration (robot time)"),
                            tr("Recorded span"),
                            tr("Items placed"),
                            tr("Navigation (driven over / items)"),
                            tr("Detection (detected / driven over)"),
                            tr("Pickup (picked / detected)"),
                            tr("Total (picked / items)"),
                            tr("Removed outside the chain"),
                            tr("False detections"),
                            tr("Distractors picked"),
                            tr("Detections recorded"),
                            tr("Poses recorded"),
                            tr("Track length"),
                            tr("Mean speed (track length / robot time)")};
    table_->setRowCount(static_cast<int>(rowKeys_.size()));
    for (int r = 0; r < table_->rowCount(); ++r) {
        auto* what = new QTableWidgetItem(names[r]);
        QFont bf = what->font();
        bf.setBold(true);
        what->setFont(bf);
        table_->setItem(r, ColWhat, what);
        for (int c = ColA; c < ColumnCount; ++c)
            table_->setItem(r, c, new QTableWidgetItem(kDash));
    }
    split->addWidget(table_);

    auto* mapBox = new QWidget(split);
    auto* ml = new QVBoxLayout(mapBox);
    ml->setContentsMargins(0, 0, 0, 0);
    map_ = new map::MapView(mapBox);
    map_->setObjectName(QStringLiteral("compareMap"));
    map_->setMinimumSize(320, 260);
    map_->setToolTip(tr("Both tracks; click near track A to move the replay there"));
    for (int i = 0; i < 2; ++i) {
        tracks_[i] = new map::PolylineLayer(i == 0 ? QStringLiteral("compareTrackA") : QStringLiteral("compareTrackB"),
                                            i == 0 ? tr("Track of trial A") : tr("Track of trial B"), map::z::kTrail + i);
        map_->addLayer(tracks_[i]);
    }
    // A: thick with a white edge; B: thin with arrows: the styles differ, not only the colours.
    tracks_[0]->setLineStyle(QColor(0x15, 0x65, 0xc0), 5.0, Qt::white, 8.0);
    tracks_[1]->setLineStyle(QColor(0xe6, 0x7e, 0x00), 2.0, Qt::black, 3.5);
    tracks_[1]->setArrows(70.0, 1e-6); // at every zoom (0 would mean never)
    markers_ = new ReviewCompareMarkers;
    map_->addLayer(markers_);
    map_->viewport()->installEventFilter(this);
    ml->addWidget(map_, 1);
    legend_ = new QLabel(mapBox);
    legend_->setObjectName(QStringLiteral("compareLegend"));
    legend_->setWordWrap(true);
    legend_->setTextFormat(Qt::RichText);
    ml->addWidget(legend_);
    split->addWidget(mapBox);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({600, 400}); // most of the height for the table: its rows are the comparison
    layout->addWidget(split, 1);
    clear();
}

CompareTrialsWidget::~CompareTrialsWidget() = default;

int CompareTrialsWidget::rowOf(const QString& key) const
{
    return static_cast<int>(rowKeys_.indexOf(key));
}

QString CompareTrialsWidget::legendText() const
{
    return legend_->text();
}

QPointF CompareTrialsWidget::markerScenePos(int which) const
{
    return markers_->scenePos(which).value_or(QPointF());
}

void CompareTrialsWidget::clear()
{
    ids_[0] = ids_[1] = 0;
    fitBounds_ = QRectF();
    for (int i = 0; i < 2; ++i) {
        points_[i].clear();
        tracks_[i]->setPolyline(nullptr);
        markers_->setPosition(i, std::nullopt, map_->frame());
    }
    for (int r = 0; r < table_->rowCount(); ++r)
        for (int c = ColA; c < ColumnCount; ++c)
            table_->item(r, c)->setText(kDash);
    title_->setText(tr("Choose two trials to compare"));
    legend_->clear();
}

void CompareTrialsWidget::showTrial(const records::TrialStore& store, qint64 trialId)
{
    // The trial B was becomes A: comparing a trial with itself says nothing (the audit's
    // "A: trial 2 ... B: trial 2"), so B is dropped until another is chosen.
    showTrials(store, trialId, ids_[1] == trialId ? 0 : ids_[1]);
}

void CompareTrialsWidget::showTrials(const records::TrialStore& store, qint64 trialA, qint64 trialB)
{
    Loaded loaded[2];
    std::vector<records::TrialStore::TrackPoint> points[2];
    const qint64 ids[2] = {trialA, trialB};
    try {
        for (int i = 0; i < 2; ++i) {
            if (ids[i] == 0)
                continue;
            const auto trial = store.trial(ids[i]);
            if (!trial)
                throw std::runtime_error("records: no trial " + std::to_string(ids[i]));
            loaded[i].trial = *trial;
            loaded[i].figures = reviewFiguresOf(*trial, store.groundTruth(ids[i]));
            loaded[i].counts = store.counts(ids[i]);
            loaded[i].span = store.timeSpan(ids[i]);
            if (loaded[i].span)
                points[i] = store.track(ids[i], loaded[i].span->first, loaded[i].span->second);
        }
    } catch (const std::exception& e) {
        clear();
        const QString message = tr("Cannot compare trials %1 and %2: %3").arg(trialA).arg(trialB).arg(QString::fromUtf8(e.what()));
        title_->setText(message);
        emit loadFailed(message);
        return;
    }
    for (int i = 0; i < 2; ++i) {
        ids_[i] = ids[i];
        starts_us_[i] = loaded[i].span ? loaded[i].span->first : 0;
        points_[i] = std::move(points[i]);
    }
    // One map frame for both: the first point of A (else of B).
    const auto& originTrack = !points_[0].empty() ? points_[0] : points_[1];
    if (!originTrack.empty())
        map_->setOrigin(GeoPoint{originTrack.front().lat_deg, originTrack.front().lon_deg, 0.0});
    QRectF bounds;
    for (int i = 0; i < 2; ++i) {
        QVector<QPointF> scene;
        scene.reserve(static_cast<qsizetype>(points_[i].size()));
        for (const auto& p : points_[i])
            scene.append(map_->frame().toScene(GeoPoint{p.lat_deg, p.lon_deg, 0.0}));
        for (qsizetype k = 1; k < scene.size(); ++k)
            loaded[i].length_m += std::hypot(scene[k].x() - scene[k - 1].x(), scene[k].y() - scene[k - 1].y());
        tracks_[i]->setPolyline(scene.isEmpty() ? nullptr : map::PolylineLod::build(scene));
        if (!scene.isEmpty())
            bounds = bounds.isNull() ? tracks_[i]->polyline()->bounds() : bounds.united(tracks_[i]->polyline()->bounds());
    }
    fitBounds_ = bounds.isNull() ? QRectF() : bounds.adjusted(-2, -2, 2, 2);
    if (!fitBounds_.isNull())
        map_->fitSceneRect(fitBounds_);
    fillTable(loaded[0], loaded[1]);
    const auto describe = [](const Loaded& l, qint64 id) {
        return id == 0 ? tr("none chosen") : tr("trial %1, %2, %3").arg(id).arg(QString::fromStdString(l.trial.fieldName), QString::fromStdString(l.trial.startedUtc));
    };
    title_->setText(tr("A: %1 \u2003 B: %2").arg(describe(loaded[0], ids_[0]), describe(loaded[1], ids_[1])));
    legend_->setText(tr("<b>A</b> <span style='color:#1565c0'>\u2501\u2501</span> thick blue line with a white edge, marker \u25cf A: %1 "
                        "(%2 points)<br><b>B</b> <span style='color:#e67e00'>\u2500\u25b6\u2500</span> thin orange line with arrows, "
                        "marker \u25a0 B: %3 (%4 points)")
                         .arg(describe(loaded[0], ids_[0]).toHtmlEscaped())
                         .arg(points_[0].size())
                         .arg(describe(loaded[1], ids_[1]).toHtmlEscaped())
                         .arg(points_[1].size()));
    setCursorTime(starts_us_[0]);
}

void CompareTrialsWidget::fillTable(const Loaded& a, const Loaded& b)
{
    const bool have[2] = {ids_[0] != 0, ids_[1] != 0};
    const Loaded* l[2] = {&a, &b};
    const auto set = [&](const QString& key, const QString& va, const QString& vb, const QString& diff) {
        const int r = rowOf(key);
        table_->item(r, ColA)->setText(have[0] ? va : kDash);
        table_->item(r, ColB)->setText(have[1] ? vb : kDash);
        table_->item(r, ColDifference)->setText(have[0] && have[1] ? diff : kDash);
    };
    const auto words = [&](const QString& key, const QString& va, const QString& vb) {
        set(key, va, vb, va == vb ? tr("same") : tr("differs"));
    };
    const auto count = [&](const QString& key, double va, double vb, int decimals, const QString& unit) {
        set(key, decimal(va, decimals) + unit, decimal(vb, decimals) + unit, signedNumber(vb - va, decimals, unit));
    };
    words(QStringLiteral("trial"), QString::number(ids_[0]), QString::number(ids_[1]));
    words(QStringLiteral("field"), QString::fromStdString(a.trial.fieldName), QString::fromStdString(b.trial.fieldName));
    words(QStringLiteral("robot"), QString::fromStdString(a.trial.robotName), QString::fromStdString(b.trial.robotName));
    words(QStringLiteral("outcome"), TrialsTableModel::outcomeText(a.trial.outcome), TrialsTableModel::outcomeText(b.trial.outcome));
    words(QStringLiteral("started"), QString::fromStdString(a.trial.startedUtc), QString::fromStdString(b.trial.startedUtc));
    const auto seconds = [&](const QString& key, const std::optional<double> va, const std::optional<double> vb) {
        set(key, durationText(va), durationText(vb), va && vb ? signedNumber(*vb - *va, 1, tr(" s")) : kDash);
    };
    seconds(QStringLiteral("duration"), a.trial.duration_s, b.trial.duration_s);
    std::optional<double> span[2];
    for (int i = 0; i < 2; ++i)
        if (l[i]->span)
            span[i] = double(l[i]->span->second - l[i]->span->first) / 1e6;
    seconds(QStringLiteral("recorded"), span[0], span[1]);
    const bool known[2] = {a.figures.source != FiguresSource::None, b.figures.source != FiguresSource::None};
    const auto figureText = [&](int i, int n, int d, const std::optional<double>& ratio) {
        return known[i] ? tr("%1 = %2").arg(fractionText(n, d), percentText(ratio)) : tr("no truth");
    };
    const auto stage = [&](const QString& key, int which) {
        const records::TableIv& fa = a.figures.figures;
        const records::TableIv& fb = b.figures.figures;
        const auto parts = [which](const records::TableIv& f) {
            switch (which) {
            case 0:
                return std::tuple{f.drivenOver, f.items, f.navigation};
            case 1:
                return std::tuple{f.detected, f.drivenOver, f.detection};
            case 2:
                return std::tuple{f.pickedOfDetected, f.detected, f.pickup};
            default:
                return std::tuple{f.pickedOfDetected, f.items, f.total};
            }
        };
        const auto [na, da, ra] = parts(fa);
        const auto [nb, db, rb] = parts(fb);
        const QString diff = known[0] && known[1] && ra && rb ? signedNumber(100.0 * (*rb - *ra), 0, tr(" points")) : kDash;
        set(key, figureText(0, na, da, ra), figureText(1, nb, db, rb), diff);
    };
    const auto truthCount = [&](const QString& key, int va, int vb) {
        set(key, known[0] ? QString::number(va) : tr("no truth"), known[1] ? QString::number(vb) : tr("no truth"),
            known[0] && known[1] ? signedNumber(vb - va, 0, QString()) : kDash);
    };
    truthCount(QStringLiteral("items"), a.figures.figures.items, b.figures.figures.items);
    stage(QStringLiteral("navigation"), 0);
    stage(QStringLiteral("detection"), 1);
    stage(QStringLiteral("pickup"), 2);
    stage(QStringLiteral("total"), 3);
    truthCount(QStringLiteral("outside"), a.figures.figures.removedOutsideChain, b.figures.figures.removedOutsideChain);
    truthCount(QStringLiteral("false"), a.figures.figures.falseDetections, b.figures.figures.falseDetections);
    truthCount(QStringLiteral("distractors"), a.figures.figures.distractorsPicked, b.figures.figures.distractorsPicked);
    count(QStringLiteral("detections"), double(a.counts.detections), double(b.counts.detections), 0, QString());
    count(QStringLiteral("poses"), double(a.counts.poses), double(b.counts.poses), 0, QString());
    count(QStringLiteral("length"), a.length_m, b.length_m, 1, tr(" m"));
    // Over robot time (armed to the end), not the recorded span: a demo at 10x recorded 697 s of
    // driving in 53 s and read 2.74 m/s for a robot that never went above 0.42.
    std::optional<double> speed[2];
    for (int i = 0; i < 2; ++i)
        if (l[i]->trial.duration_s && *l[i]->trial.duration_s > 0)
            speed[i] = l[i]->length_m / *l[i]->trial.duration_s;
    const auto speedText = [&](int i) { return speed[i] ? decimal(*speed[i], 2) + tr(" m/s") : kDash; };
    set(QStringLiteral("speed"), speedText(0), speedText(1), speed[0] && speed[1] ? signedNumber(*speed[1] - *speed[0], 2, tr(" m/s")) : kDash);
}

void CompareTrialsWidget::setCursorTime(qint64 t_us)
{
    const qint64 elapsed = t_us - starts_us_[0];
    for (int i = 0; i < 2; ++i) {
        const auto& pts = points_[i];
        if (pts.empty()) {
            markers_->setPosition(i, std::nullopt, map_->frame());
            continue;
        }
        const qint64 t = starts_us_[i] + elapsed;
        auto it = std::upper_bound(pts.begin(), pts.end(), t, [](qint64 v, const records::TrialStore::TrackPoint& p) { return v < p.t_us; });
        if (it != pts.begin())
            --it;
        markers_->setPosition(i, GeoPoint{it->lat_deg, it->lon_deg, 0.0}, map_->frame());
    }
}

bool CompareTrialsWidget::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == map_->viewport() && event->type() == QEvent::Resize && !fitBounds_.isNull()) {
        // Shown (or resized) after the trials were loaded: both tracks fill the map again.
        QTimer::singleShot(0, this, [this] {
            if (!fitBounds_.isNull())
                map_->fitSceneRect(fitBounds_);
        });
    } else if (watched == map_->viewport() && event->type() == QEvent::MouseButtonPress) {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton)
            pressPos_ = e->position().toPoint();
    } else if (watched == map_->viewport() && event->type() == QEvent::MouseButtonRelease) {
        auto* e = static_cast<QMouseEvent*>(event);
        const QPoint at = e->position().toPoint();
        // A click, not the end of a pan: the nearest point of track A within 12 px.
        if (e->button() == Qt::LeftButton && (at - pressPos_).manhattanLength() <= 4 && !points_[0].empty()) {
            const QPointF scene = map_->mapToScene(at);
            const double reach_m = 12.0 / std::max(1e-9, map_->pixelsPerMetre());
            double best = reach_m * reach_m;
            qint64 bestT = -1;
            for (const auto& p : points_[0]) {
                const QPointF s = map_->frame().toScene(GeoPoint{p.lat_deg, p.lon_deg, 0.0});
                const double d2 = (s.x() - scene.x()) * (s.x() - scene.x()) + (s.y() - scene.y()) * (s.y() - scene.y());
                if (d2 <= best) {
                    best = d2;
                    bestT = p.t_us;
                }
            }
            if (bestT >= 0)
                emit seekRequested(bestT);
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace parkbot::ui::review
