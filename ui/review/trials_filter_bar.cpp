#include "parkbot/ui/review/trials_filter_bar.hpp"

#include "parkbot/records/rows.hpp"
#include "parkbot/ui/review/trials_filter_proxy.hpp"
#include "parkbot/ui/review/trials_table_model.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include <set>

namespace parkbot::ui::review {

TrialsFilterBar::TrialsFilterBar(TrialsFilterProxy* proxy, QWidget* parent)
    : QWidget(parent)
    , proxy_(proxy)
{
    filling_ = true; // the combos signal while they are filled
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    const auto combo = [this](const QString& name, const QString& tip) {
        auto* c = new QComboBox(this);
        c->setObjectName(name);
        c->setToolTip(tip);
        c->setSizeAdjustPolicy(QComboBox::AdjustToContents);
        c->setMinimumContentsLength(10);
        connect(c, &QComboBox::currentIndexChanged, this, &TrialsFilterBar::apply);
        return c;
    };
    field_ = combo(QStringLiteral("filterField"), tr("Show only the trials on this field"));
    robot_ = combo(QStringLiteral("filterRobot"), tr("Show only the trials of this robot"));
    outcome_ = combo(QStringLiteral("filterOutcome"), tr("Show only the trials that ended this way"));
    outcome_->addItem(tr("Any outcome"), QString());
    for (const char* o : {"completed", "aborted", "e-stopped", "failed", "interrupted"})
        outcome_->addItem(TrialsTableModel::outcomeText(o), QString::fromLatin1(o));
    outcome_->addItem(TrialsTableModel::outcomeText(""), QStringLiteral("recording"));

    const auto dateEdit = [this](const QString& name, QCheckBox** check, const QString& text, const QString& tip) {
        *check = new QCheckBox(text, this);
        (*check)->setObjectName(name + QStringLiteral("Check"));
        (*check)->setToolTip(tip);
        auto* d = new QDateEdit(QDate::currentDate(), this);
        d->setObjectName(name);
        d->setCalendarPopup(true);
        d->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
        d->setToolTip(tip);
        d->setEnabled(false);
        connect(*check, &QCheckBox::toggled, d, &QWidget::setEnabled);
        connect(*check, &QCheckBox::toggled, this, &TrialsFilterBar::apply);
        connect(d, &QDateEdit::dateChanged, this, &TrialsFilterBar::apply);
        return d;
    };
    from_ = dateEdit(QStringLiteral("filterFrom"), &fromOn_, tr("From"), tr("Only trials started on or after this day (local time)"));
    to_ = dateEdit(QStringLiteral("filterTo"), &toOn_, tr("To"), tr("Only trials started on or before this day (local time)"));
    clear_ = new QPushButton(tr("Clear filters"), this);
    clear_->setObjectName(QStringLiteral("filterClear"));
    clear_->setToolTip(tr("Show every trial again"));
    connect(clear_, &QPushButton::clicked, this, &TrialsFilterBar::clear);

    grid->addWidget(new QLabel(tr("Field"), this), 0, 0);
    grid->addWidget(field_, 0, 1);
    grid->addWidget(new QLabel(tr("Robot"), this), 0, 2);
    grid->addWidget(robot_, 0, 3);
    grid->addWidget(new QLabel(tr("Outcome"), this), 1, 0);
    grid->addWidget(outcome_, 1, 1);
    grid->addWidget(clear_, 1, 3);
    grid->addWidget(fromOn_, 2, 0);
    grid->addWidget(from_, 2, 1);
    grid->addWidget(toOn_, 2, 2);
    grid->addWidget(to_, 2, 3);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    filling_ = false;
    setChoices({});
}

void TrialsFilterBar::setChoices(const std::vector<records::TrialRow>& trials)
{
    std::set<QString> fields, robots;
    for (const auto& t : trials) {
        if (!t.fieldName.empty())
            fields.insert(QString::fromStdString(t.fieldName));
        if (!t.robotName.empty())
            robots.insert(QString::fromStdString(t.robotName));
    }
    filling_ = true;
    const auto refill = [](QComboBox* c, const QString& any, const std::set<QString>& values) {
        const QString keep = c->currentData().toString();
        c->clear();
        c->addItem(any, QString());
        for (const QString& v : values)
            c->addItem(v, v);
        c->setCurrentIndex(std::max(0, c->findData(keep)));
    };
    refill(field_, tr("Any field"), fields);
    refill(robot_, tr("Any robot"), robots);
    filling_ = false;
    apply();
}

void TrialsFilterBar::clear()
{
    filling_ = true;
    field_->setCurrentIndex(0);
    robot_->setCurrentIndex(0);
    outcome_->setCurrentIndex(0);
    fromOn_->setChecked(false);
    toOn_->setChecked(false);
    filling_ = false;
    apply();
}

void TrialsFilterBar::apply()
{
    if (filling_ || !proxy_)
        return;
    proxy_->setFieldFilter(field_->currentData().toString());
    proxy_->setRobotFilter(robot_->currentData().toString());
    proxy_->setOutcomeFilter(outcome_->currentData().toString());
    proxy_->setDateRange(fromOn_->isChecked() ? from_->date() : QDate(), toOn_->isChecked() ? to_->date() : QDate());
}

} // namespace parkbot::ui::review
