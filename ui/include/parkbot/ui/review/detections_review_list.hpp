#pragma once
// The detections of a recorded trial as a table: the camera's thumbnail (JPEG from the
// store), the time since the trial's start, p(trash), the position, and what became of it
// (an icon of its own shape and the word: picked, missed, aborted, too large, or no pickup
// reported). Clicking a row or activating it (Enter, double click) asks the replay to go to
// the detection's time; the replay's time selects the latest detection at or before it.
// Reads the store only inside showTrial(); keeps no pointer to it.

#include "parkbot/records/trial_store.hpp"

#include <QWidget>

#include <vector>

class QLabel;
class QTableWidget;

namespace parkbot::ui::review {

class DetectionsReviewList : public QWidget {
    Q_OBJECT
public:
    enum Column { ColImage, ColTime, ColP, ColPosition, ColOutcome, ColCount };
    /// Thumbnails are shown at this size (pixels, aspect kept).
    static constexpr int kThumbWidth_px = 120;
    static constexpr int kThumbHeight_px = 90;

    explicit DetectionsReviewList(QWidget* parent = nullptr);

    /// Loads the trial's detections with their thumbnails. A store error is shown in the
    /// list's caption and emitted as loadFailed (nothing thrown).
    void showTrial(const parkbot::records::TrialStore& store, qint64 trialId);
    void clear();

    int count() const { return static_cast<int>(rows_.size()); }
    /// The detection time of row (UNIX microseconds).
    qint64 detectionTime(int row) const;
    QTableWidget* table() const { return table_; }
    QString captionText() const;

public slots:
    /// Selects the latest detection at or before t_us (UNIX microseconds) without seeking.
    void setCursorTime(qint64 t_us);

signals:
    /// A detection was clicked or activated: go to its time (UNIX microseconds).
    void seekRequested(qint64 t_us);
    void loadFailed(const QString& message);

private:
    void emitSeek(int row);

    QLabel* caption_;
    QTableWidget* table_;
    std::vector<qint64> rows_; ///< t_us of each row, time order
    qint64 origin_us_ = 0;
};

} // namespace parkbot::ui::review
