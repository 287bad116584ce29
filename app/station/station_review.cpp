#include "station_review.hpp"

#include "parkbot/records/sqlite_trial_store.hpp"
#include "parkbot/ui/main_window.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/review_panels.hpp"
#include "parkbot/ui/review/review_window.hpp"

#include <QAction>
#include <QMenu>
#include <QMessageBox>
#include <QScreen>

#include <exception>
#include <optional>
#include <string>

namespace parkbot::station {

StationReview::StationReview(ui::MainWindow& window, QString databasePath, QObject* parent)
    : QObject(parent)
    , window_(window)
    , path_(std::move(databasePath))
{
    action_ = new QAction(tr("&Review trials..."), this);
    action_->setObjectName(QStringLiteral("actionReviewTrials"));
    action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    action_->setToolTip(tr("Replay, compare, annotate and export the trials recorded in the station's database"));
    action_->setStatusTip(action_->toolTip());
    connect(action_, &QAction::triggered, this, &StationReview::openReview);
    QMenu* file = window_.fileMenu();
    QAction* quit = file->actions().isEmpty() ? nullptr : file->actions().constLast();
    file->insertAction(quit, action_);
    file->insertSeparator(quit);
}

StationReview::~StationReview()
{
    delete review_; // before the store it reads
}

ui::review::ReviewWindow* StationReview::reviewWindow() const { return review_.data(); }

bool StationReview::openReview()
{
    if (!review_) {
        try {
            records::SqliteStoreOptions options;
            options.recoverOnOpen = false; // the recorder's own store recovers; this one may share the process
            store_ = std::make_unique<records::SqliteTrialStore>(path_.toStdString(), options);
        } catch (const std::exception& e) {
            QMessageBox::warning(&window_, tr("Review trials"),
                                 tr("The records database %1 could not be opened for review: %2").arg(path_, QString::fromUtf8(e.what())));
            return false;
        }
        // A window of its own (the operator keeps the live map beside it), closed and deleted with
        // the station's window, before the store it reads (ours outlives the main window).
        review_ = new ui::review::ReviewWindow(*store_, &window_);
        ui::review::addStandardReviewPanels(*review_, store_.get());
        if (const QScreen* screen = window_.screen()) // a window of its own: most of the screen
            review_->resize(screen->availableGeometry().size() * 0.9);
        emit reviewWindowCreated(review_);
    } else {
        review_->refresh(); // trials recorded since it was last shown
    }
    review_->show();
    review_->raise();
    review_->activateWindow();
    return true;
}

bool StationReview::openLatestTrial()
{
    if (!openReview())
        return false;
    std::optional<records::TrialId> latest;
    std::string latestStart;
    try {
        for (const records::TrialRow& t : store_->listTrials())
            if (!latest || t.startedUtc > latestStart) { // ISO 8601 UTC strings sort by time
                latest = t.id;
                latestStart = t.startedUtc;
            }
    } catch (const std::exception& e) {
        QMessageBox::warning(review_, tr("Review trials"), tr("The trials could not be listed: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    if (!latest || !review_->openTrial(*latest))
        return false;
    review_->clock()->jumpToEnd();
    return true;
}

} // namespace parkbot::station
