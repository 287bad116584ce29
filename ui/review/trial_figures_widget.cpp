#include "parkbot/ui/review/trial_figures_widget.hpp"

#include "parkbot/ui/review/review_figures.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"
#include "parkbot/ui/review/review_truth_editor.hpp"

#include "parkbot/ui/scaled_font.hpp"
#include "parkbot/ui/local_number.hpp"

#include <QDateTime>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <stdexcept>

namespace parkbot::ui::review {


TrialFiguresWidget::TrialFiguresWidget(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("trialFiguresWidget"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    outer->addWidget(scroll);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);

    // Table IV.
    auto* figuresBox = new QGroupBox(tr("Table IV figures"), content);
    auto* fl = new QVBoxLayout(figuresBox);
    figures_ = new QTableWidget(FigureRowCount, FigureColumnCount, figuresBox);
    figures_->setObjectName(QStringLiteral("figuresTable"));
    figures_->setHorizontalHeaderLabels({tr("Stage"), tr("Counted"), tr("n/N"), tr("%")});
    figures_->verticalHeader()->hide();
    figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    figures_->setSelectionMode(QAbstractItemView::NoSelection);
    figures_->setFocusPolicy(Qt::NoFocus);
    figures_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    figures_->horizontalHeader()->setStretchLastSection(true);
    figures_->setFont(scaledFont(font(), 1.15, false));
    figures_->setToolTip(tr("The paper's figures; they nest: driven over \u2287 detected \u2287 picked"));
    const QStringList stages{tr("Navigation"), tr("Detection"), tr("Pickup"), tr("Total")};
    const QStringList counted{tr("driven over / items"), tr("detected / driven over"), tr("picked / detected"), tr("picked / items")};
    for (int r = 0; r < FigureRowCount; ++r) {
        auto* stage = new QTableWidgetItem(stages[r]);
        stage->setFont(scaledFont(font(), 1.15, true));
        figures_->setItem(r, ColStage, stage);
        figures_->setItem(r, ColCounts, new QTableWidgetItem(counted[r]));
        for (int c : {int(ColFraction), int(ColPercent)}) {
            auto* v = new QTableWidgetItem;
            v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            v->setFont(scaledFont(font(), 1.15, true));
            figures_->setItem(r, c, v);
        }
    }
    figures_->resizeRowsToContents();
    figures_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    figures_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    figures_->setFixedHeight(figures_->horizontalHeader()->sizeHint().height() + FigureRowCount * figures_->rowHeight(0) + 2 * figures_->frameWidth());
    fl->addWidget(figures_);
    auto* figureFacts = new QFormLayout;
    figureFacts->addRow(tr("Also:"), fact(QStringLiteral("chain")));
    figureFacts->addRow(tr("Truth:"), fact(QStringLiteral("source")));
    figureFacts->addRow(tr("So far:"), fact(QStringLiteral("cursor")));
    fl->addLayout(figureFacts);
    layout->addWidget(figuresBox);

    // The trial's facts.
    auto* factsBox = new QGroupBox(tr("Trial"), content);
    auto* form = new QFormLayout(factsBox);
    form->addRow(tr("Outcome:"), fact(QStringLiteral("outcome")));
    form->addRow(tr("Duration:"), fact(QStringLiteral("duration")));
    form->addRow(tr("Field:"), fact(QStringLiteral("field")));
    form->addRow(tr("Robot:"), fact(QStringLiteral("robot")));
    form->addRow(tr("Operator:"), fact(QStringLiteral("operator")));
    form->addRow(tr("Started (UTC):"), fact(QStringLiteral("started")));
    form->addRow(tr("Ended (UTC):"), fact(QStringLiteral("ended")));
    form->addRow(tr("Software:"), fact(QStringLiteral("software")));
    form->addRow(tr("Model:"), fact(QStringLiteral("model")));
    form->addRow(tr("Thresholds:"), fact(QStringLiteral("thresholds")));
    facts_.value(QStringLiteral("outcome"))->setFont(scaledFont(font(), 1.15, true));
    auto* go = new QHBoxLayout;
    goStart_ = new QPushButton(tr("Go to the start"), factsBox);
    goStart_->setObjectName(QStringLiteral("figuresGoStart"));
    goStart_->setToolTip(tr("Move the replay to the trial's first record"));
    connect(goStart_, &QPushButton::clicked, this, [this] { emit seekRequested(start_us_); });
    goEnd_ = new QPushButton(tr("Go to the end"), factsBox);
    goEnd_->setObjectName(QStringLiteral("figuresGoEnd"));
    goEnd_->setToolTip(tr("Move the replay to the trial's last record"));
    connect(goEnd_, &QPushButton::clicked, this, [this] { emit seekRequested(end_us_); });
    go->addWidget(goStart_);
    go->addWidget(goEnd_);
    go->addStretch(1);
    form->addRow(go);
    layout->addWidget(factsBox);

    truth_ = new ReviewTruthEditor(content);
    connect(truth_, &ReviewTruthEditor::saveRequested, this, &TrialFiguresWidget::saveGroundTruth);
    layout->addWidget(truth_);

    auto* notesBox = new QGroupBox(tr("Notes"), content);
    notesBox_ = notesBox;
    auto* nl = new QVBoxLayout(notesBox);
    notes_ = new QPlainTextEdit(notesBox);
    notes_->setObjectName(QStringLiteral("trialNotes"));
    notes_->setToolTip(tr("The operator's notes on this trial (weather, grass, what went wrong)"));
    notes_->setMinimumHeight(90);
    notes_->setTabChangesFocus(true);
    nl->addWidget(notes_);
    auto* nb = new QHBoxLayout;
    notesStatus_ = new QLabel(notesBox);
    notesStatus_->setObjectName(QStringLiteral("notesStatus"));
    notesStatus_->setWordWrap(true);
    nb->addWidget(notesStatus_, 1);
    saveNotes_ = new QPushButton(tr("Save &notes"), notesBox);
    saveNotes_->setObjectName(QStringLiteral("saveNotes"));
    saveNotes_->setToolTip(tr("Write the notes to the trial"));
    connect(saveNotes_, &QPushButton::clicked, this, &TrialFiguresWidget::saveNotes);
    nb->addWidget(saveNotes_);
    nl->addLayout(nb);
    layout->addWidget(notesBox);
    layout->addStretch(1);
    clear();
}

QLabel* TrialFiguresWidget::fact(const QString& key)
{
    auto* label = new QLabel(this);
    label->setObjectName(QStringLiteral("fact_") + key);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setTextFormat(Qt::PlainText);
    facts_.insert(key, label);
    return label;
}

QString TrialFiguresWidget::factText(const QString& key) const
{
    const QLabel* l = facts_.value(key);
    return l ? l->text() : QString();
}

void TrialFiguresWidget::setNotesVisible(bool visible) { notesBox_->setVisible(visible); }

QString TrialFiguresWidget::notesStatusText() const
{
    return notesStatus_->text();
}

void TrialFiguresWidget::clear()
{
    trialId_ = 0;
    start_us_ = end_us_ = 0;
    detectionTimes_.clear();
    pickupTimes_.clear();
    for (QLabel* l : std::as_const(facts_))
        l->setText(QStringLiteral("\u2013"));
    for (int r = 0; r < FigureRowCount; ++r)
        for (int c : {int(ColFraction), int(ColPercent)})
            figures_->item(r, c)->setText(QStringLiteral("\u2013"));
    notes_->clear();
    notesStatus_->clear();
    truth_->setTruth(std::nullopt, {}, {});
    updateEditability();
}

void TrialFiguresWidget::setWritableStore(records::TrialStore* store)
{
    writable_ = store;
    updateEditability();
}

void TrialFiguresWidget::updateEditability()
{
    const bool open = trialId_ != 0;
    const bool can = open && writable_ != nullptr;
    const QString why = !open ? tr("Open a trial to edit its ground truth and notes.")
                              : tr("The records database is open read-only here: ground truth and notes cannot be saved.");
    truth_->setEditable(can, can ? QString() : why);
    notes_->setReadOnly(!can);
    saveNotes_->setEnabled(can);
    saveNotes_->setToolTip(can ? tr("Write the notes to the trial") : why);
    goStart_->setEnabled(open);
    goEnd_->setEnabled(open);
}

void TrialFiguresWidget::showTrial(const records::TrialStore& store, qint64 trialId)
{
    std::optional<records::TrialRow> trial;
    std::vector<records::GroundTruthRow> truth;
    std::vector<records::GroundTruthItemRow> items;
    std::vector<records::TrialStore::Detection> detections;
    std::optional<std::pair<std::int64_t, std::int64_t>> span;
    try {
        trial = store.trial(trialId);
        if (!trial)
            throw std::runtime_error("records: no trial " + std::to_string(trialId));
        truth = store.groundTruth(trialId);
        items = store.groundTruthItems(trialId);
        detections = store.detections(trialId, false);
        span = store.timeSpan(trialId);
    } catch (const std::exception& e) {
        clear();
        const QString message = tr("Cannot show trial %1: %2").arg(trialId).arg(QString::fromUtf8(e.what()));
        facts_.value(QStringLiteral("outcome"))->setText(message);
        emit loadFailed(message);
        return;
    }
    trialId_ = trialId;
    start_us_ = span ? span->first : 0;
    end_us_ = span ? span->second : 0;
    detectionTimes_.clear();
    pickupTimes_.clear();
    for (const auto& d : detections) {
        detectionTimes_.push_back(d.row.t_us);
        if (d.outcome == "picked")
            pickupTimes_.push_back(d.pickup_t_us.value_or(d.row.t_us));
    }
    std::sort(detectionTimes_.begin(), detectionTimes_.end());
    std::sort(pickupTimes_.begin(), pickupTimes_.end());

    const auto text = [](const std::string& s) { return s.empty() ? QStringLiteral("\u2013") : QString::fromStdString(s); };
    QString outcome = TrialsTableModel::outcomeText(trial->outcome);
    if (!trial->error.empty())
        outcome += QStringLiteral(": ") + QString::fromStdString(trial->error);
    facts_.value(QStringLiteral("outcome"))->setText(outcome);
    const std::optional<double> recorded = span ? std::optional<double>(double(span->second - span->first) / 1e6) : std::nullopt;
    facts_.value(QStringLiteral("duration"))
        ->setText(tr("%1 robot time (armed to end); %2 recorded").arg(durationText(trial->duration_s), durationText(recorded)));
    facts_.value(QStringLiteral("field"))
        ->setText(trial->fieldVersionId ? tr("%1 (version id %2)").arg(text(trial->fieldName)).arg(trial->fieldVersionId) : text(trial->fieldName));
    facts_.value(QStringLiteral("robot"))->setText(text(trial->robotName));
    facts_.value(QStringLiteral("operator"))->setText(text(trial->operatorName));
    facts_.value(QStringLiteral("started"))->setText(text(trial->startedUtc));
    facts_.value(QStringLiteral("ended"))->setText(trial->endedUtc.empty() ? tr("still recording") : QString::fromStdString(trial->endedUtc));
    facts_.value(QStringLiteral("software"))->setText(text(trial->softwareVersion));
    facts_.value(QStringLiteral("model"))->setText(text(trial->modelVersion));
    const std::string th = trial->thresholdsJson;
    facts_.value(QStringLiteral("thresholds"))->setText(th.empty() || th == "{}" ? tr("not recorded") : QString::fromStdString(th));
    showFigures(*trial, truth);
    const ReviewFigures f = reviewFiguresOf(*trial, truth);
    truth_->setTruth(f.operatorTruth, items, f.figures);
    notes_->setPlainText(QString::fromStdString(trial->notes));
    notesStatus_->clear();
    updateEditability();
    setCursorTime(end_us_);
}

void TrialFiguresWidget::showFigures(const records::TrialRow& trial, const std::vector<records::GroundTruthRow>& truth)
{
    const ReviewFigures r = reviewFiguresOf(trial, truth);
    const records::TableIv& f = r.figures;
    const bool known = r.source != FiguresSource::None;
    const int num[FigureRowCount] = {f.drivenOver, f.detected, f.pickedOfDetected, f.pickedOfDetected};
    const int den[FigureRowCount] = {f.items, f.drivenOver, f.detected, f.items};
    const std::optional<double> ratio[FigureRowCount] = {f.navigation, f.detection, f.pickup, f.total};
    for (int row = 0; row < FigureRowCount; ++row) {
        figures_->item(row, ColFraction)->setText(known ? fractionText(num[row], den[row]) : QStringLiteral("\u2013"));
        figures_->item(row, ColPercent)->setText(known ? percentText(ratio[row]) : QStringLiteral("\u2013"));
    }
    facts_.value(QStringLiteral("source"))->setText(figuresSourceText(r.source));
    facts_.value(QStringLiteral("chain"))
        ->setText(known ? tr("%1 removed outside the chain (not in total) \u00b7 %2 false detections \u00b7 %3 distractors picked")
                              .arg(f.removedOutsideChain)
                              .arg(f.falseDetections)
                              .arg(f.distractorsPicked)
                        : QStringLiteral("\u2013"));
}

void TrialFiguresWidget::setCursorTime(qint64 t_us)
{
    if (trialId_ == 0)
        return;
    const auto upTo = [t_us](const std::vector<qint64>& v) { return static_cast<int>(std::upper_bound(v.begin(), v.end(), t_us) - v.begin()); };
    facts_.value(QStringLiteral("cursor"))
        ->setText(tr("at %1 s: %2 of %3 detections, %4 of %5 pickups")
                      .arg(decimal(double(std::clamp(t_us, start_us_, end_us_) - start_us_) / 1e6, 1))
                      .arg(upTo(detectionTimes_))
                      .arg(detectionTimes_.size())
                      .arg(upTo(pickupTimes_))
                      .arg(pickupTimes_.size()));
}

void TrialFiguresWidget::saveNotes()
{
    if (!writable_ || trialId_ == 0)
        return;
    try {
        writable_->setNote(trialId_, notes_->toPlainText().toStdString());
    } catch (const std::exception& e) {
        const QString message = tr("The notes were not saved: %1").arg(QString::fromUtf8(e.what()));
        notesStatus_->setText(QStringLiteral("\u26a0 ") + message);
        emit saveFailed(message);
        return;
    }
    notesStatus_->setText(tr("\u2714 Notes saved at %1").arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"))));
    emit notesSaved(trialId_);
}

void TrialFiguresWidget::saveGroundTruth()
{
    if (!writable_ || trialId_ == 0)
        return;
    const QStringList problems = truth_->problems();
    if (!problems.isEmpty())
        return; // the editor shows them; Save is disabled while there are any
    try {
        writable_->setOperatorTruth(trialId_, truth_->truth(), truth_->items());
        // Read back what was written: the figures shown are the database's.
        const std::optional<records::TrialRow> trial = writable_->trial(trialId_);
        if (trial)
            showFigures(*trial, writable_->groundTruth(trialId_));
    } catch (const std::exception& e) {
        const QString message = tr("The ground truth was not saved: %1").arg(QString::fromUtf8(e.what()));
        truth_->setStatus(message, false);
        emit saveFailed(message);
        return;
    }
    truth_->setStatus(tr("Ground truth saved at %1; the figures above use it.").arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"))),
                      true);
    emit groundTruthSaved(trialId_);
}

} // namespace parkbot::ui::review
