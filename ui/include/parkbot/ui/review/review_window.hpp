#pragma once
// Reviewing recorded trials (issue 12, "Review"): on the left the trials table (sortable,
// filtered by field, robot, outcome and date); on the right the opened trial's replay: the map
// (field, trail, detections, robot at the recorded pose for the replay time), the timeline,
// play/pause, speed, the time and a jump-to-time field; under the table the trial's notes
// (saved through TrialStore::setNote). The toolbar exports the trial (tlog, CSV, GeoJSON,
// MCAP through records' trial_export) and deletes it after a confirmation. More panels (plots, detections,
// Table IV, compare) dock in through addReviewPanel().
//
// The window never opens a database: it is handed a TrialStore (the station passes a second
// connection on its records file, a test a store on its own file) that outlives it.
//
// Keyboard (anywhere in the replay side): Space play/pause, Left/Right 1 s, Shift+Left/Right
// 10 s, Home/End; in the table Enter opens the selected trial.

#include "parkbot/records/trial_store.hpp"

#include <QMainWindow>
#include <QPointer>

#include <optional>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QLineEdit;
class QMenu;
class QPlainTextEdit;
class QPushButton;
class QTableView;

namespace parkbot::ui::map {
class MapView;
}

namespace parkbot::ui::review {

class ReplayClock;
class ReplayController;
class TimelineWidget;
class TrialsFilterBar;
class TrialsFilterProxy;
class TrialsTableModel;

enum class ExportFormat { Tlog, Csv, GeoJson, Mcap };
/// The format's name as the command line spells it (`parkbot trials export --format`).
QString exportFormatName(ExportFormat format);

class ReviewWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit ReviewWindow(records::TrialStore& store, QWidget* parent = nullptr);
    ~ReviewWindow() override;

    records::TrialStore& store() const { return store_; }
    /// The replay's clock: connect plots' setCursorTime to timeChanged, their seekRequested to jumpTo.
    ReplayClock* clock() const;
    ReplayController* replay() const { return replay_; }
    /// The opened trial (nullopt: none).
    std::optional<records::TrialId> currentTrialId() const;
    /// Its row as it was when opened (notes: as last saved).
    const records::TrialRow* currentTrial() const;

    /// Adds a panel as a dock on the right (tabbed with the other review panels), with a Panels
    /// menu entry. When the widget has a slot setCursorTime(qint64) it is connected to the
    /// clock's timeChanged, and a signal seekRequested(qint64) to the clock's jumpTo; it is
    /// told the current time at once. showTrial(store, id) is the caller's to connect to
    /// trialOpened (the window cannot call a method it does not know).
    QDockWidget* addReviewPanel(const QString& title, QWidget* panel);

    // Parts, for the station and tests.
    TrialsTableModel* trialsModel() const { return model_; }
    TrialsFilterProxy* trialsProxy() const { return proxy_; }
    TrialsFilterBar* filterBar() const { return filters_; }
    QTableView* trialsView() const { return table_; }
    map::MapView* mapView() const { return map_; }
    TimelineWidget* timeline() const { return timeline_; }
    QPushButton* playButton() const { return play_; }
    QComboBox* speedCombo() const { return speed_; }
    QLabel* timeLabel() const { return time_; }
    QLineEdit* jumpEdit() const { return jump_; }
    QPlainTextEdit* notesEdit() const { return notes_; }
    QAction* openAction() const { return openAction_; }
    QAction* deleteAction() const { return deleteAction_; }
    QAction* notesAction() const { return notesAction_; }
    QAction* saveNotesAction() const { return saveNotesAction_; }
    QAction* exportAction(ExportFormat format) const;

public slots:
    /// Re-reads the trial list (keeps the selection when the trial is still there).
    void refresh();
    /// Opens trial id for replay; false with a visible message when it cannot.
    bool openTrial(records::TrialId id);
    /// Opens the trial selected in the table.
    bool openSelected();
    /// Writes the opened trial to path (a folder for CSV); false with a visible message.
    bool exportTrial(parkbot::ui::review::ExportFormat format, const QString& path);
    /// Asks (QMessageBox), then deletes the opened or selected trial. False when refused or cancelled.
    bool deleteTrial();
    /// Saves the notes editor's text as the opened trial's notes.
    bool saveNotes();
    /// Saves the notes when they differ from what was loaded or last saved (true when nothing
    /// needed saving or it was saved). Opening another trial, deleting one and closing the window
    /// call it: typed notes were lost without a word.
    bool saveNotesIfChanged();
    /// Interprets the jump field's text (h:mm:ss, m:ss or seconds since the start) and jumps.
    bool jumpToText(const QString& text);

signals:
    /// A trial is open for replay (connect review panels' showTrial(store(), id) here).
    void trialOpened(qint64 trialId);
    /// The replay was closed (the trial deleted, or another failed to open).
    void trialClosed();
    void trialDeleted(qint64 trialId);
    void notesSaved(qint64 trialId);
    /// Something went wrong (also shown in the status bar).
    void errorOccurred(const QString& text);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildTable();
    QWidget* buildReplay();
    void buildActions();
    QWidget* buildNotes();
    void buildShortcuts(QWidget* replaySide);
    void updateTime(qint64 t_us);
    void updatePlaying(bool playing);
    void updateActions();
    void showError(const QString& text, bool dialog);
    void chooseExport(ExportFormat format);
    std::optional<records::TrialId> selectedTrialId() const;

    records::TrialStore& store_;
    TrialsTableModel* model_ = nullptr;
    TrialsFilterProxy* proxy_ = nullptr;
    TrialsFilterBar* filters_ = nullptr;
    QTableView* table_ = nullptr;
    map::MapView* map_ = nullptr;
    ReplayController* replay_ = nullptr;
    TimelineWidget* timeline_ = nullptr;
    QLabel* title_ = nullptr;
    QPushButton* play_ = nullptr;
    QComboBox* speed_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* clockTime_ = nullptr;
    QLineEdit* jump_ = nullptr;
    QPlainTextEdit* notes_ = nullptr;
    QString notesBaseline_; ///< the opened trial's notes as loaded or last saved
    QPushButton* saveNotesButton_ = nullptr;
    QDockWidget* lastPanel_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* refreshAction_ = nullptr;
    QAction* deleteAction_ = nullptr;
    QAction* notesAction_ = nullptr;
    QAction* saveNotesAction_ = nullptr;
    QAction* exportActions_[4] = {};
    QMenu* panelsMenu_ = nullptr;
};

} // namespace parkbot::ui::review
