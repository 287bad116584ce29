#include "parkbot/ui/review/review_panels.hpp"

#include "parkbot/ui/review/compare_trials_widget.hpp"
#include "parkbot/ui/review/detections_review_list.hpp"
#include "parkbot/ui/review/replay_clock.hpp"
#include "parkbot/ui/review/review_plots_panel.hpp"
#include "parkbot/ui/review/review_window.hpp"
#include "parkbot/ui/review/trial_figures_widget.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"

#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace parkbot::ui::review {
namespace {

/// The trial selected in the window's table (not necessarily the one replayed); 0 when none.
qint64 selectedTrial(ReviewWindow& window)
{
    const QModelIndex index = window.trialsView()->currentIndex();
    return index.isValid() ? index.data(TrialsTableModel::TrialIdRole).toLongLong() : 0;
}

/// The comparison with its control: trial A follows the replay, trial B is the one selected
/// in the table when the operator presses the button.
QWidget* wrapCompare(ReviewWindow& window, CompareTrialsWidget* compare)
{
    auto* box = new QWidget(&window);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* hint = new QLabel(QObject::tr("A: the trial being replayed. B: select another trial in the table, then compare."), box);
    hint->setWordWrap(true);
    auto* button = new QPushButton(QObject::tr("Compare with the &selected trial"), box);
    button->setObjectName(QStringLiteral("compareWithSelected"));
    button->setToolTip(QObject::tr("Show the replayed trial (A) beside the trial selected in the table (B)"));
    auto* message = new QLabel(box);
    message->setWordWrap(true);
    layout->addWidget(hint);
    layout->addWidget(button);
    layout->addWidget(message);
    layout->addWidget(compare, 1);
    QObject::connect(button, &QPushButton::clicked, compare, [&window, compare, message] {
        const auto a = window.currentTrialId();
        const qint64 b = selectedTrial(window);
        if (!a) {
            message->setText(QObject::tr("Open a trial first (double-click it in the table): it becomes A."));
            return;
        }
        if (b == 0 || b == *a) {
            message->setText(QObject::tr("Select a different trial in the table: it becomes B."));
            return;
        }
        message->clear();
        compare->showTrials(window.store(), *a, b);
    });
    return box;
}

} // namespace

ReviewPanels addStandardReviewPanels(ReviewWindow& window, records::TrialStore* writable)
{
    ReviewPanels p;
    p.plots = new ReviewPlotsPanel(&window);
    p.detections = new DetectionsReviewList(&window);
    p.figures = new TrialFiguresWidget(&window);
    p.compare = new CompareTrialsWidget(&window);
    p.figures->setWritableStore(writable);
    p.figures->setNotesVisible(false); // the window's own notes editor sits under the table

    QDockWidget* plotsDock = window.addReviewPanel(QObject::tr("Plots"), p.plots);
    window.addReviewPanel(QObject::tr("Detections"), p.detections);
    window.addReviewPanel(QObject::tr("Figures"), p.figures);
    // The compare widget's cursor and seek connect by name; its box only adds the button.
    QWidget* compareBox = wrapCompare(window, p.compare);
    window.addReviewPanel(QObject::tr("Compare"), compareBox);
    QObject::connect(window.clock(), &ReplayClock::timeChanged, p.compare, &CompareTrialsWidget::setCursorTime);
    QObject::connect(p.compare, &CompareTrialsWidget::seekRequested, window.clock(), &ReplayClock::jumpTo);
    plotsDock->raise(); // the tab shown first: the plots follow the replay

    QObject::connect(&window, &ReviewWindow::trialOpened, &window, [&window, p](qint64 id) {
        p.plots->showTrial(window.store(), id);
        p.detections->showTrial(window.store(), id);
        p.figures->showTrial(window.store(), id);
        p.compare->showTrial(window.store(), id);
    });
    QObject::connect(&window, &ReviewWindow::trialClosed, &window, [p] {
        p.plots->clear();
        p.detections->clear();
        p.figures->clear();
        p.compare->clear();
    });
    // The operator's count is the trial's Table IV from now on: the table shows it at once.
    QObject::connect(p.figures, &TrialFiguresWidget::groundTruthSaved, &window, [&window] { window.refresh(); });
    for (auto* sender : {static_cast<QObject*>(p.plots), static_cast<QObject*>(p.detections), static_cast<QObject*>(p.figures),
                         static_cast<QObject*>(p.compare)}) {
        QObject::connect(sender, SIGNAL(loadFailed(QString)), &window, SIGNAL(errorOccurred(QString)));
    }
    return p;
}

} // namespace parkbot::ui::review
