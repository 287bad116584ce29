#include "parkbot/ui/review/review_window.hpp"

#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/replay_controller.hpp"
#include "parkbot/ui/review/timeline_widget.hpp"
#include "parkbot/ui/review/trials_filter_bar.hpp"
#include "parkbot/ui/review/trials_filter_proxy.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"

#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QFontDatabase>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTimeZone>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <exception>
#include <iterator>

namespace parkbot::ui::review {

namespace {

constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50};

} // namespace

ReviewWindow::ReviewWindow(records::TrialStore& store, QWidget* parent)
    : QMainWindow(parent)
    , store_(store)
{
    setObjectName(QStringLiteral("reviewWindow"));
    setWindowTitle(tr("Parkbot — review trials"));
    setAutoFillBackground(true);
    buildTable();
    QWidget* replaySide = buildReplay();
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->setObjectName(QStringLiteral("reviewSplitter"));
    auto* left = new QWidget(split);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(6, 6, 6, 6);
    leftLayout->addWidget(filters_);
    leftLayout->addWidget(table_, 1);
    leftLayout->addWidget(buildNotes());
    split->addWidget(left);
    split->addWidget(replaySide);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({760, 840});
    setCentralWidget(split);
    buildActions();
    buildShortcuts(replaySide);
    resize(1600, 1000);
    refresh();
    updateActions();
}

ReviewWindow::~ReviewWindow() = default;

ReplayClock* ReviewWindow::clock() const { return replay_->clock(); }

std::optional<records::TrialId> ReviewWindow::currentTrialId() const
{
    if (!replay_->isOpen())
        return std::nullopt;
    return replay_->trialId();
}

const records::TrialRow* ReviewWindow::currentTrial() const { return replay_->isOpen() ? &replay_->trial() : nullptr; }

void ReviewWindow::buildTable()
{
    model_ = new TrialsTableModel(this);
    proxy_ = new TrialsFilterProxy(this);
    proxy_->setSourceModel(model_);
    filters_ = new TrialsFilterBar(proxy_, this);
    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("trialsTable"));
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(TrialsTableModel::Started, Qt::DescendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    // What the narrow table shows first: which trial, when, how it ended and its Table IV
    // total; the field and robot (also in the opened trial's title) after them. The outcome
    // was the sixth column, out of view at 1366 px.
    QHeaderView* header = table_->horizontalHeader();
    const int order[] = {TrialsTableModel::Id,    TrialsTableModel::Started,  TrialsTableModel::Outcome,
                         TrialsTableModel::Total, TrialsTableModel::Field,    TrialsTableModel::Robot,
                         TrialsTableModel::Duration, TrialsTableModel::Navigation, TrialsTableModel::Detection,
                         TrialsTableModel::Pickup};
    for (int visual = 0; visual < int(std::size(order)); ++visual)
        header->moveSection(header->visualIndex(order[visual]), visual);
    table_->setToolTip(tr("Double-click a trial or press Enter to replay it"));
    connect(table_, &QTableView::activated, this, [this](const QModelIndex&) { openSelected(); });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] { updateActions(); });
}

QWidget* ReviewWindow::buildReplay()
{
    auto* side = new QWidget(this);
    side->setObjectName(QStringLiteral("replaySide"));
    auto* v = new QVBoxLayout(side);
    v->setContentsMargins(6, 6, 6, 6);
    title_ = new QLabel(tr("No trial open: pick one in the table and press Enter"), side);
    title_->setObjectName(QStringLiteral("replayTitle"));
    QFont tf = title_->font();
    tf.setBold(true);
    tf.setPointSizeF(tf.pointSizeF() * 1.2);
    title_->setFont(tf);
    title_->setWordWrap(true);
    v->addWidget(title_);

    map_ = new map::MapView(side);
    map_->setObjectName(QStringLiteral("replayMap"));
    v->addWidget(map_, 1);
    replay_ = new ReplayController(map_, this);
    connect(replay_, &ReplayController::errorOccurred, this, [this](const QString& t) { showError(t, false); });

    timeline_ = new TimelineWidget(side);
    timeline_->setObjectName(QStringLiteral("replayTimeline"));
    timeline_->setClock(replay_->clock());
    v->addWidget(timeline_);

    auto* controls = new QHBoxLayout;
    play_ = new QPushButton(side);
    play_->setObjectName(QStringLiteral("playButton"));
    play_->setToolTip(tr("Play or pause the replay (Space)"));
    play_->setMinimumWidth(play_->fontMetrics().horizontalAdvance(tr("\u275A\u275A Pause")) + 40);
    connect(play_, &QPushButton::clicked, replay_->clock(), &ReplayClock::togglePlay);
    controls->addWidget(play_);

    auto* speedLabel = new QLabel(tr("Speed"), side);
    speed_ = new QComboBox(side);
    speed_->setObjectName(QStringLiteral("speedCombo"));
    speed_->setToolTip(tr("Replay speed: 0.1x to 50x real time"));
    speedLabel->setBuddy(speed_);
    for (double s : kSpeeds)
        speed_->addItem(tr("%1x").arg(s), s);
    speed_->setCurrentIndex(speed_->findData(1.0));
    connect(speed_, &QComboBox::currentIndexChanged, this, [this] { replay_->clock()->setSpeed(speed_->currentData().toDouble()); });
    controls->addWidget(speedLabel);
    controls->addWidget(speed_);

    time_ = new QLabel(side);
    time_->setObjectName(QStringLiteral("timeLabel"));
    time_->setToolTip(tr("Replay time since the trial's start / the trial's length"));
    QFont big = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    big.setPointSizeF(std::max(18.0, time_->font().pointSizeF() * 2.0));
    big.setBold(true);
    time_->setFont(big);
    time_->setMinimumWidth(QFontMetrics(big).horizontalAdvance(QStringLiteral("00:00:00.0 / 00:00:00")) + 16);
    time_->setAlignment(Qt::AlignCenter);
    controls->addWidget(time_);
    clockTime_ = new QLabel(side);
    clockTime_->setObjectName(QStringLiteral("clockTimeLabel"));
    clockTime_->setToolTip(tr("The local time of day at the replay time"));
    clockTime_->setMinimumWidth(clockTime_->fontMetrics().horizontalAdvance(tr("at %1").arg(QStringLiteral("00:00:00"))) + 10);
    controls->addStretch(1);
    // The clock time and the jump box on a row of their own: on one row with the big time the
    // replay side alone needed about 880 px, and the window 1463 px (1568 in German), wider than
    // a 1366 px field laptop.
    auto* controls2 = new QHBoxLayout;
    controls2->addWidget(clockTime_);
    controls2->addStretch(1);

    auto* jumpLabel = new QLabel(tr("Go to"), side);
    jump_ = new QLineEdit(side);
    jump_->setObjectName(QStringLiteral("jumpEdit"));
    jump_->setPlaceholderText(tr("h:mm:ss"));
    jump_->setToolTip(tr("Time since the trial's start (h:mm:ss, m:ss or seconds); Enter jumps there"));
    jump_->setMinimumWidth(jump_->fontMetrics().horizontalAdvance(QStringLiteral("00:00:00.0")) + 24);
    jumpLabel->setBuddy(jump_);
    connect(jump_, &QLineEdit::returnPressed, this, [this] { jumpToText(jump_->text()); });
    controls2->addWidget(jumpLabel);
    controls2->addWidget(jump_);
    v->addLayout(controls);
    v->addLayout(controls2);

    ReplayClock* c = replay_->clock();
    connect(c, &ReplayClock::timeChanged, this, &ReviewWindow::updateTime);
    connect(c, &ReplayClock::spanChanged, this, [this] { updateTime(replay_->clock()->time_us()); });
    connect(c, &ReplayClock::playingChanged, this, &ReviewWindow::updatePlaying);
    connect(c, &ReplayClock::speedChanged, this, [this](double s) {
        const int i = speed_->findData(s);
        if (i >= 0 && i != speed_->currentIndex())
            speed_->setCurrentIndex(i);
    });
    updatePlaying(false);
    updateTime(0);
    return side;
}

void ReviewWindow::buildActions()
{
    QToolBar* bar = addToolBar(tr("Review"));
    bar->setObjectName(QStringLiteral("reviewToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    QMenu* trialMenu = menuBar()->addMenu(tr("&Trial"));
    const auto action = [this](const QString& text, const QString& name, const QString& tip) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        return a;
    };
    openAction_ = action(tr("&Open"), QStringLiteral("actionOpenTrial"), tr("Replay the trial selected in the table (Enter)"));
    connect(openAction_, &QAction::triggered, this, &ReviewWindow::openSelected);
    refreshAction_ = action(tr("&Refresh"), QStringLiteral("actionRefreshTrials"), tr("Read the list of trials again (F5)"));
    refreshAction_->setShortcut(QKeySequence::Refresh);
    connect(refreshAction_, &QAction::triggered, this, &ReviewWindow::refresh);

    auto* exportMenu = new QMenu(tr("&Export"), this);
    exportMenu->setObjectName(QStringLiteral("exportMenu"));
    const QString exportTips[] = {
        tr("MAVLink telemetry log (QGroundControl, Mission Planner): every frame both ways"),
        tr("A folder of CSV files, one per table, time first (PlotJuggler)"),
        tr("The track, detections and pickups as GeoJSON (QGIS, geojson.io)"),
        tr("An MCAP file with pose, classification, detection and event channels (Foxglove, Lichtblick)"),
    };
    const QString exportTexts[] = {tr("Export as &tlog..."), tr("Export as &CSV..."), tr("Export as &GeoJSON..."), tr("Export as &MCAP...")};
    for (int i = 0; i < 4; ++i) {
        const auto f = static_cast<ExportFormat>(i);
        exportActions_[i] = action(exportTexts[i], QStringLiteral("actionExport_") + exportFormatName(f), exportTips[i]);
        connect(exportActions_[i], &QAction::triggered, this, [this, f] { chooseExport(f); });
        exportMenu->addAction(exportActions_[i]);
    }
    deleteAction_ = action(tr("&Delete..."), QStringLiteral("actionDeleteTrial"),
                           tr("Delete the trial and everything recorded with it, after a confirmation"));
    deleteAction_->setShortcut(QKeySequence::Delete);
    deleteAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    table_->addAction(deleteAction_); // Delete in the table only, not while typing notes
    connect(deleteAction_, &QAction::triggered, this, &ReviewWindow::deleteTrial);

    saveNotesAction_ = action(tr("&Save notes"), QStringLiteral("actionSaveNotes"), tr("Save the notes in the records database (Ctrl+S)"));
    saveNotesAction_->setShortcut(QKeySequence::Save);
    connect(saveNotesAction_, &QAction::triggered, this, &ReviewWindow::saveNotes);
    connect(saveNotesButton_, &QPushButton::clicked, this, &ReviewWindow::saveNotes);
    notesAction_ = action(tr("&Notes"), QStringLiteral("actionTrialNotes"), tr("Show and edit the trial's notes"));
    connect(notesAction_, &QAction::triggered, this, [this] { notes_->setFocus(); });

    auto* exportButton = new QToolButton(bar);
    exportButton->setObjectName(QStringLiteral("exportButton"));
    exportButton->setText(tr("Export"));
    exportButton->setToolTip(tr("Export the opened trial as tlog, CSV, GeoJSON or MCAP"));
    exportButton->setMenu(exportMenu);
    exportButton->setPopupMode(QToolButton::InstantPopup);
    bar->addAction(openAction_);
    bar->addAction(refreshAction_);
    bar->addSeparator();
    bar->addWidget(exportButton);
    bar->addAction(deleteAction_);
    bar->addAction(notesAction_);
    trialMenu->addAction(openAction_);
    trialMenu->addAction(refreshAction_);
    trialMenu->addSeparator();
    trialMenu->addMenu(exportMenu);
    trialMenu->addAction(deleteAction_);
    trialMenu->addAction(notesAction_);
    trialMenu->addAction(saveNotesAction_);
    trialMenu->addSeparator();
    auto* close = action(tr("&Close"), QStringLiteral("actionCloseReview"), tr("Close the review window"));
    close->setShortcut(QKeySequence::Close);
    connect(close, &QAction::triggered, this, &QWidget::close);
    trialMenu->addAction(close);
    panelsMenu_ = menuBar()->addMenu(tr("&Panels"));
}

QWidget* ReviewWindow::buildNotes()
{
    auto* box = new QWidget(this);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 4, 0, 0);
    auto* label = new QLabel(tr("Notes"), box);
    QFont bold = label->font();
    bold.setBold(true);
    label->setFont(bold);
    notes_ = new QPlainTextEdit(box);
    notes_->setObjectName(QStringLiteral("notesEdit"));
    notes_->setPlaceholderText(tr("Notes on this trial: weather, lawn, what went wrong..."));
    notes_->setToolTip(tr("The opened trial's notes, saved in the records database (Ctrl+S)"));
    notes_->setFixedHeight(notes_->fontMetrics().lineSpacing() * 5 + 14);
    label->setBuddy(notes_);
    saveNotesButton_ = new QPushButton(tr("Save notes"), box);
    saveNotesButton_->setObjectName(QStringLiteral("saveNotesButton"));
    saveNotesButton_->setToolTip(tr("Save the notes in the records database (Ctrl+S)"));
    grid->addWidget(label, 0, 0);
    grid->addWidget(saveNotesButton_, 0, 1, Qt::AlignRight);
    grid->addWidget(notes_, 1, 0, 1, 2);
    return box;
}

void ReviewWindow::buildShortcuts(QWidget* replaySide)
{
    // On the whole replay side (map, timeline, buttons): the map's own arrow-key panning gives
    // way to stepping. The jump field keeps its keys (a line edit overrides shortcuts).
    ReplayClock* c = replay_->clock();
    const auto key = [replaySide](QKeySequence seq, auto fn) {
        auto* s = new QShortcut(seq, replaySide);
        s->setContext(Qt::WidgetWithChildrenShortcut);
        QObject::connect(s, &QShortcut::activated, replaySide, fn);
    };
    key(QKeySequence(Qt::Key_Space), [c] { c->togglePlay(); });
    key(QKeySequence(Qt::Key_Left), [c] { c->step(-ReplayClock::kStep_us); });
    key(QKeySequence(Qt::Key_Right), [c] { c->step(ReplayClock::kStep_us); });
    key(QKeySequence(Qt::SHIFT | Qt::Key_Left), [c] { c->step(-ReplayClock::kLargeStep_us); });
    key(QKeySequence(Qt::SHIFT | Qt::Key_Right), [c] { c->step(ReplayClock::kLargeStep_us); });
    key(QKeySequence(Qt::Key_Home), [c] { c->jumpToStart(); });
    key(QKeySequence(Qt::Key_End), [c] { c->jumpToEnd(); });
}

QAction* ReviewWindow::exportAction(ExportFormat format) const { return exportActions_[static_cast<int>(format)]; }

QDockWidget* ReviewWindow::addReviewPanel(const QString& title, QWidget* panel)
{
    auto* dock = new QDockWidget(title, this);
    QString name = title;
    name.remove(QLatin1Char('&'));
    dock->setObjectName(QStringLiteral("dockReview_") + name.simplified().replace(QLatin1Char(' '), QLatin1Char('_')));
    dock->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    if (lastPanel_)
        tabifyDockWidget(lastPanel_, dock);
    lastPanel_ = dock;
    panelsMenu_->addAction(dock->toggleViewAction());
    // The shared time cursor, by name: the panels come from another library this one does not link.
    const QMetaObject* mo = panel->metaObject();
    ReplayClock* c = replay_->clock();
    if (mo->indexOfSlot("setCursorTime(qint64)") >= 0) {
        connect(c, SIGNAL(timeChanged(qint64)), panel, SLOT(setCursorTime(qint64)));
        if (c->hasSpan())
            QMetaObject::invokeMethod(panel, "setCursorTime", Q_ARG(qint64, c->time_us()));
    }
    if (mo->indexOfSignal("seekRequested(qint64)") >= 0)
        connect(panel, SIGNAL(seekRequested(qint64)), c, SLOT(jumpTo(qint64)));
    return dock;
}

void ReviewWindow::refresh()
{
    const auto keep = selectedTrialId();
    try {
        std::vector<records::TrialRow> rows = store_.listTrials();
        filters_->setChoices(rows);
        model_->setTrials(std::move(rows));
    } catch (const std::exception& e) {
        showError(tr("Could not read the list of trials: %1").arg(QString::fromUtf8(e.what())), false);
        return;
    }
    if (keep) {
        const int row = model_->rowOf(*keep);
        if (row >= 0)
            table_->selectRow(proxy_->mapFromSource(model_->index(row, 0)).row());
    }
    statusBar()->showMessage(tr("%n trials", nullptr, static_cast<int>(model_->trials().size())), 4000);
    updateActions();
}

std::optional<records::TrialId> ReviewWindow::selectedTrialId() const
{
    const QModelIndex current = table_->currentIndex();
    if (!current.isValid())
        return std::nullopt;
    return proxy_->data(current, TrialsTableModel::TrialIdRole).toLongLong();
}

bool ReviewWindow::openSelected()
{
    const auto id = selectedTrialId();
    if (!id) {
        statusBar()->showMessage(tr("Select a trial in the table first"), 5000);
        return false;
    }
    return openTrial(*id);
}

bool ReviewWindow::openTrial(records::TrialId id)
{
    saveNotesIfChanged(); // the trial being left keeps what was typed
    QString error;
    if (!replay_->open(store_, id, &error)) {
        title_->setText(tr("No trial open"));
        timeline_->setEvents({});
        notes_->clear();
        updateActions();
        emit trialClosed();
        return false; // the controller reported the error
    }
    const records::TrialRow& t = replay_->trial();
    const auto started = TrialsTableModel::startedMicros(t);
    title_->setText(tr("Trial %1 · %2 · %3 · %4 · started %5")
                        .arg(t.id)
                        .arg(t.fieldName.empty() ? tr("(no field)") : QString::fromStdString(t.fieldName))
                        .arg(t.robotName.empty() ? tr("(unknown robot)") : QString::fromStdString(t.robotName))
                        .arg(TrialsTableModel::outcomeText(t.outcome))
                        .arg(started ? QDateTime::fromMSecsSinceEpoch(*started / 1000, QTimeZone::utc()).toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                     : QString::fromStdString(t.startedUtc)));
    timeline_->setEvents(replay_->events());
    notes_->setPlainText(QString::fromStdString(t.notes));
    notesBaseline_ = notes_->toPlainText();
    replay_->fitToTrial();
    updateTime(replay_->clock()->time_us());
    updateActions();
    if (!replay_->fieldProblem().isEmpty())
        statusBar()->showMessage(replay_->fieldProblem(), 8000);
    timeline_->setFocus(); // Space plays at once
    emit trialOpened(id);
    return true;
}

void ReviewWindow::updateTime(qint64 t_us)
{
    ReplayClock* c = replay_->clock();
    if (!c->hasSpan()) {
        time_->setText(QStringLiteral("–:–– / –:––"));
        clockTime_->clear();
        return;
    }
    time_->setText(tr("%1 / %2").arg(ReplayClock::formatOffset(t_us - c->start_us(), 1), ReplayClock::formatOffset(c->end_us() - c->start_us(), 1)));
    clockTime_->setText(tr("at %1").arg(QDateTime::fromMSecsSinceEpoch(t_us / 1000, QTimeZone::utc()).toLocalTime().toString(QStringLiteral("HH:mm:ss"))));
}

void ReviewWindow::updatePlaying(bool playing)
{
    // Symbol and word: the state is never told by an icon's colour.
    play_->setText(playing ? tr("\u275A\u275A Pause") : tr("\u25B6 Play"));
}

void ReviewWindow::updateActions()
{
    const bool open = replay_->isOpen();
    const bool selected = open || selectedTrialId().has_value();
    for (QAction* a : exportActions_)
        a->setEnabled(open);
    deleteAction_->setEnabled(selected);
    notesAction_->setEnabled(open);
    saveNotesAction_->setEnabled(open);
    notes_->setEnabled(open);
    saveNotesButton_->setEnabled(open);
    play_->setEnabled(open);
    jump_->setEnabled(open);
}

void ReviewWindow::showError(const QString& text, bool dialog)
{
    statusBar()->showMessage(text, 15000);
    emit errorOccurred(text);
    if (dialog)
        QMessageBox::warning(this, tr("Review trials"), text);
}

bool ReviewWindow::jumpToText(const QString& text)
{
    ReplayClock* c = replay_->clock();
    const auto offset = ReplayClock::parseOffset(text);
    if (!offset || !c->hasSpan()) {
        showError(tr("'%1' is not a time: type h:mm:ss, m:ss or seconds since the start").arg(text), false);
        return false;
    }
    c->jumpTo(c->start_us() + *offset);
    return true;
}

} // namespace parkbot::ui::review
