#pragma once
// One trial's figures and facts for the review: the paper's Table IV (navigation = driven
// over / items, detection = detected / driven over, pickup = picked / detected, total =
// picked / items, each as n/N and %), the litter removed outside that chain, duration,
// outcome, field, robot, operator, software and model versions and the decision thresholds;
// the operator's ground truth (review_truth_editor.hpp) and the trial's notes, both editable
// and written through the writable store the window hands over (setWritableStore).
//
// Reads the reading store only inside showTrial(); the writable store is kept (the caller
// keeps it alive while it is set).

#include "parkbot/records/trial_store.hpp"

#include <QHash>
#include <QWidget>

#include <vector>

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace parkbot::ui::review {

class ReviewTruthEditor;

class TrialFiguresWidget : public QWidget {
    Q_OBJECT
public:
    enum FigureRow { RowNavigation, RowDetection, RowPickup, RowTotal, FigureRowCount };
    enum FigureColumn { ColStage, ColCounts, ColFraction, ColPercent, FigureColumnCount };

    explicit TrialFiguresWidget(QWidget* parent = nullptr);

    /// Shows the trial (row, figures, ground truth, notes). A store error is shown and
    /// emitted as loadFailed (nothing thrown).
    void showTrial(const parkbot::records::TrialStore& store, qint64 trialId);
    void clear();
    /// Where edits of notes and ground truth go (a store opened for writing); nullptr:
    /// read-only, the editors say so.
    void setWritableStore(parkbot::records::TrialStore* store);
    /// Hides the notes editor where the host window has its own (the review window does).
    void setNotesVisible(bool visible);

    qint64 trialId() const { return trialId_; }
    QTableWidget* figuresTable() const { return figures_; }
    ReviewTruthEditor* truthEditor() const { return truth_; }
    QPlainTextEdit* notesEdit() const { return notes_; }
    QPushButton* saveNotesButton() const { return saveNotes_; }
    /// The text of a fact by its key: outcome, duration, field, robot, operator, started,
    /// ended, software, model, thresholds, source, chain, cursor.
    QString factText(const QString& key) const;
    QString notesStatusText() const;

public slots:
    /// Counts the detections and pickups up to t_us (UNIX microseconds) for the "so far" line.
    void setCursorTime(qint64 t_us);
    void saveNotes();
    void saveGroundTruth();

signals:
    /// "Go to the start / end" buttons: UNIX microseconds.
    void seekRequested(qint64 t_us);
    void notesSaved(qint64 trialId);
    void groundTruthSaved(qint64 trialId);
    void loadFailed(const QString& message);
    void saveFailed(const QString& message);

private:
    void showFigures(const parkbot::records::TrialRow& trial, const std::vector<parkbot::records::GroundTruthRow>& truth);
    QLabel* fact(const QString& key);
    void updateEditability();

    QHash<QString, QLabel*> facts_;
    QTableWidget* figures_;
    ReviewTruthEditor* truth_;
    QPlainTextEdit* notes_;
    QPushButton* saveNotes_;
    QWidget* notesBox_ = nullptr;
    QLabel* notesStatus_;
    QPushButton* goStart_;
    QPushButton* goEnd_;
    parkbot::records::TrialStore* writable_ = nullptr;
    qint64 trialId_ = 0;
    qint64 start_us_ = 0, end_us_ = 0;
    std::vector<qint64> detectionTimes_;
    std::vector<qint64> pickupTimes_; ///< picked ones
};

} // namespace parkbot::ui::review
