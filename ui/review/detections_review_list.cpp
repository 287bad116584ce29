#include "parkbot/ui/review/detections_review_list.hpp"

#include "parkbot/ui/livemap/detection_outcome.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QHeaderView>
#include <QImage>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPixmap>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace parkbot::ui::review {

namespace {
using livemap::DetectionOutcome;

DetectionOutcome outcomeOf(const std::string& outcome)
{
    if (outcome == "picked")
        return DetectionOutcome::Picked;
    if (outcome.empty())
        return DetectionOutcome::Pending;
    return DetectionOutcome::Missed; // missed, aborted, too large: the item is still on the lawn
}

QString outcomeLabel(const std::string& outcome)
{
    if (outcome.empty())
        return DetectionsReviewList::tr("no pickup reported");
    if (outcome == "picked")
        return DetectionsReviewList::tr("picked");
    if (outcome == "missed")
        return DetectionsReviewList::tr("missed");
    if (outcome == "aborted")
        return DetectionsReviewList::tr("aborted");
    if (outcome == "too large")
        return DetectionsReviewList::tr("too large");
    return QString::fromStdString(outcome);
}

QString latLonText(double lat, double lon)
{
    return DetectionsReviewList::tr("%1\u00b0 %2, %3\u00b0 %4")
        .arg(std::abs(lat), 0, 'f', 7)
        .arg(lat >= 0 ? DetectionsReviewList::tr("N") : DetectionsReviewList::tr("S"))
        .arg(std::abs(lon), 0, 'f', 7)
        .arg(lon >= 0 ? DetectionsReviewList::tr("E") : DetectionsReviewList::tr("W"));
}
} // namespace

DetectionsReviewList::DetectionsReviewList(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("detectionsReviewList"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    caption_ = new QLabel(this);
    caption_->setObjectName(QStringLiteral("detectionsCaption"));
    QFont f = font();
    f.setBold(true);
    if (f.pointSizeF() > 0)
        f.setPointSizeF(f.pointSizeF() * 1.15);
    caption_->setFont(f);
    caption_->setWordWrap(true);
    layout->addWidget(caption_);

    table_ = new QTableWidget(0, ColCount, this);
    table_->setObjectName(QStringLiteral("detectionsTable"));
    table_->setHorizontalHeaderLabels({tr("Image"), tr("Time (s)"), tr("p(trash)"), tr("Position"), tr("Outcome")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->setIconSize(QSize(kThumbWidth_px, kThumbHeight_px));
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(kThumbHeight_px + 8);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setToolTip(tr("Detections with the camera's image; click one (or press Enter) to go to its time"));
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { emitSeek(row); });
    connect(table_, &QTableWidget::cellActivated, this, [this](int row, int) { emitSeek(row); });
    layout->addWidget(table_, 1);
    clear();
}

void DetectionsReviewList::clear()
{
    rows_.clear();
    table_->setRowCount(0);
    caption_->setText(tr("No trial open"));
}

void DetectionsReviewList::showTrial(const records::TrialStore& store, qint64 trialId)
{
    std::vector<records::TrialStore::Detection> detections;
    std::optional<std::pair<std::int64_t, std::int64_t>> span;
    try {
        detections = store.detections(trialId, true);
        span = store.timeSpan(trialId);
    } catch (const std::exception& e) {
        clear();
        const QString message = tr("Cannot show the detections of trial %1: %2").arg(trialId).arg(QString::fromUtf8(e.what()));
        caption_->setText(message);
        emit loadFailed(message);
        return;
    }
    std::sort(detections.begin(), detections.end(), [](const auto& a, const auto& b) { return a.row.t_us < b.row.t_us; });
    origin_us_ = span ? span->first : (detections.empty() ? 0 : detections.front().row.t_us);
    rows_.clear();
    table_->setRowCount(static_cast<int>(detections.size()));
    int picked = 0, notPicked = 0, open = 0;
    for (int r = 0; r < static_cast<int>(detections.size()); ++r) {
        const auto& d = detections[static_cast<std::size_t>(r)];
        rows_.push_back(d.row.t_us);
        auto* image = new QTableWidgetItem;
        const auto& jpeg = d.row.thumbnailJpeg;
        const QImage img = jpeg.empty() ? QImage() : QImage::fromData(jpeg.data(), static_cast<int>(jpeg.size()));
        if (!img.isNull()) {
            image->setIcon(QIcon(QPixmap::fromImage(img.scaled(kThumbWidth_px, kThumbHeight_px, Qt::KeepAspectRatio, Qt::SmoothTransformation))));
            image->setData(Qt::UserRole, img);
            image->setToolTip(tr("Camera image %1 \u00d7 %2 px").arg(img.width()).arg(img.height()));
        } else {
            image->setText(jpeg.empty() ? tr("no image") : tr("image unreadable"));
            image->setToolTip(jpeg.empty() ? tr("No thumbnail arrived for this detection")
                                           : tr("The thumbnail's %1 bytes are not an image Qt can read").arg(jpeg.size()));
        }
        table_->setItem(r, ColImage, image);
        auto* time = new QTableWidgetItem(decimal(double(d.row.t_us - origin_us_) / 1e6, 1));
        time->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, ColTime, time);
        auto* p = new QTableWidgetItem(decimal(d.row.confidence, 2));
        p->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, ColP, p);
        table_->setItem(r, ColPosition, new QTableWidgetItem(latLonText(d.row.lat_deg, d.row.lon_deg)));
        const DetectionOutcome o = outcomeOf(d.outcome);
        auto* outcome = new QTableWidgetItem(livemap::outcomeIcon(o, 22), outcomeLabel(d.outcome));
        if (d.pickup_t_us)
            outcome->setToolTip(tr("Pickup reported at %1 s").arg(decimal(double(*d.pickup_t_us - origin_us_) / 1e6, 1)));
        table_->setItem(r, ColOutcome, outcome);
        (o == DetectionOutcome::Picked ? picked : o == DetectionOutcome::Pending ? open : notPicked)++;
    }
    caption_->setText(tr("%n detection(s)", nullptr, count()) + QStringLiteral(": ")
                      + tr("%1 picked, %2 not picked, %3 without a pickup report").arg(picked).arg(notPicked).arg(open));
}

qint64 DetectionsReviewList::detectionTime(int row) const
{
    return row >= 0 && row < count() ? rows_[static_cast<std::size_t>(row)] : 0;
}

QString DetectionsReviewList::captionText() const
{
    return caption_->text();
}

void DetectionsReviewList::emitSeek(int row)
{
    if (row >= 0 && row < count())
        emit seekRequested(rows_[static_cast<std::size_t>(row)]);
}

void DetectionsReviewList::setCursorTime(qint64 t_us)
{
    const auto it = std::upper_bound(rows_.begin(), rows_.end(), t_us);
    const QSignalBlocker block(table_);
    if (it == rows_.begin()) {
        table_->clearSelection();
        return;
    }
    const int row = static_cast<int>(it - rows_.begin()) - 1;
    if (!table_->selectionModel()->isRowSelected(row, QModelIndex()))
        table_->selectRow(row);
}

} // namespace parkbot::ui::review
