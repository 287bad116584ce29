#pragma once
// The station's review of recorded trials: File > "Review trials..." (Ctrl+Shift+R) opens the
// ReviewWindow (ui/review) on the station's records file through a second SqliteTrialStore
// connection of its own, opened when the window first opens. WAL lets it read while the
// station's RecordWriter writes; it never recovers interrupted trials (the recorder's store
// does that) and writes only what the operator asks for (notes, a delete), and it holds no
// read transaction between calls, so the recorder's checkpoints are never pinned.

#include <QObject>
#include <QPointer>
#include <QString>

#include <memory>

class QAction;

namespace parkbot::records {
class SqliteTrialStore;
}
namespace parkbot::ui {
class MainWindow;
namespace review {
class ReviewWindow;
}
} // namespace parkbot::ui

namespace parkbot::station {

class StationReview : public QObject {
    Q_OBJECT
public:
    /// Adds the action to the window's File menu (before Quit). databasePath: the station's records file.
    StationReview(ui::MainWindow& window, QString databasePath, QObject* parent = nullptr);
    ~StationReview() override;

    QAction* action() const { return action_; }
    /// The review window once opened (nullptr before, or when the database could not be opened).
    ui::review::ReviewWindow* reviewWindow() const;

public slots:
    /// Opens (or raises) the review window; false with a message box when the file cannot be opened.
    bool openReview();
    /// Opens the review on the most recently started trial, shown at its end (the whole track
    /// and every detection: the overview); false when there is none or it cannot be opened.
    bool openLatestTrial();

signals:
    /// The review window was created (connect more review panels here).
    void reviewWindowCreated(parkbot::ui::review::ReviewWindow* window);

private:
    ui::MainWindow& window_;
    QString path_;
    QAction* action_ = nullptr;
    std::unique_ptr<records::SqliteTrialStore> store_;
    QPointer<ui::review::ReviewWindow> review_;
};

} // namespace parkbot::station
