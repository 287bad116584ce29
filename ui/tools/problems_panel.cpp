#include "parkbot/ui/tools/problems_panel.hpp"

#include "parkbot/ui/models/problem_list_model.hpp"
#include "parkbot/ui/tools/field_editor_controller.hpp"

#include <QApplication>
#include <QHeaderView>
#include <QIdentityProxyModel>
#include <QLabel>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>

namespace parkbot::ui::tools {

namespace {

// Adds the severity icon (a shape per severity, not only a colour) to the first column.
class SeverityIconProxy : public QIdentityProxyModel {
public:
    using QIdentityProxyModel::QIdentityProxyModel;
    QVariant data(const QModelIndex& index, int role) const override
    {
        if (role == Qt::DecorationRole && index.column() == models::ProblemListModel::SeverityColumn) {
            const int s = QIdentityProxyModel::data(index, models::ProblemListModel::SeverityRole).toInt();
            QStyle* style = QApplication::style();
            switch (static_cast<Severity>(s)) {
            case Severity::Error: return style->standardIcon(QStyle::SP_MessageBoxCritical);
            case Severity::Warning: return style->standardIcon(QStyle::SP_MessageBoxWarning);
            case Severity::Info: return style->standardIcon(QStyle::SP_MessageBoxInformation);
            }
        }
        return QIdentityProxyModel::data(index, role);
    }
};

} // namespace

ProblemsPanel::ProblemsPanel(FieldEditorController* controller, QWidget* parent)
    : QWidget(parent)
    , controller_(controller)
{
    setObjectName(QStringLiteral("problemsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("fieldSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont bold = summary_->font();
    bold.setBold(true);
    summary_->setFont(bold);
    layout->addWidget(summary_);

    model_ = new models::ProblemListModel(controller->draft(), this);
    auto* proxy = new SeverityIconProxy(this);
    proxy->setSourceModel(model_);
    table_ = new QTableView(this);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the message wraps instead
    table_->setObjectName(QStringLiteral("problemsTable"));
    table_->setModel(proxy);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setWordWrap(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(models::ProblemListModel::SeverityColumn, QHeaderView::ResizeToContents);
    // The location wraps in a column of its own width: sized to its contents, a long one ("Boundary,
    // edge 0-1 crosses edge 3-4 at ...") pushed the problem itself out of a 300 px dock.
    table_->horizontalHeader()->setSectionResizeMode(models::ProblemListModel::LocationColumn, QHeaderView::Interactive);
    table_->horizontalHeader()->resizeSection(models::ProblemListModel::LocationColumn, kLocationWidth_px);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setToolTip(tr("Problems of the field, checked on every change. Click one to show it on the map."));
    layout->addWidget(table_, 1);
    emptyNote_ = new QLabel(this);
    emptyNote_->setObjectName(QStringLiteral("problemsEmptyNote"));
    emptyNote_->setWordWrap(true);
    emptyNote_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    layout->addWidget(emptyNote_, 1);

    connect(table_, &QTableView::clicked, this, &ProblemsPanel::activate);
    connect(table_, &QTableView::activated, this, &ProblemsPanel::activate);
    connect(controller->draft(), &models::FieldDraft::changed, this, &ProblemsPanel::updateSummary);
    connect(controller, &FieldEditorController::editModeChanged, this, &ProblemsPanel::updateSummary);
    connect(controller, &FieldEditorController::statsChanged, this, &ProblemsPanel::updateSummary);
    connect(this, &ProblemsPanel::problemActivated, controller, &FieldEditorController::showProblem);
    updateSummary();
}

QString ProblemsPanel::summaryText() const
{
    return summary_->text();
}

void ProblemsPanel::updateSummary()
{
    const models::FieldDraft* draft = controller_->draft();
    const int errors = draft->errorCount();
    const int others = static_cast<int>(draft->problems().size()) - errors;
    QString text = controller_->statsText();
    if (errors > 0)
        text += QLatin1Char('\n') + tr("%n error(s): the field cannot be planned yet.", nullptr, errors);
    else if (draft->isValid())
        text += QLatin1Char('\n') + tr("Valid: ready to plan.");
    if (others > 0)
        text += QLatin1Char(' ') + tr("%n warning(s) or note(s).", nullptr, others);
    summary_->setText(text);

    const bool listed = !draft->problems().empty();
    table_->setVisible(listed);
    emptyNote_->setVisible(!listed);
    // A field with no boundary yet is itself a problem ("no boundary"), so no rows means valid.
    emptyNote_->setText(tr("No problems: every check passes. Each edit is checked again; a problem would be listed here and marked on the map."));
}

void ProblemsPanel::activate(const QModelIndex& index)
{
    if (index.isValid())
        emit problemActivated(index.row());
}

} // namespace parkbot::ui::tools
