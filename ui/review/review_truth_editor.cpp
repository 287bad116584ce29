#include "parkbot/ui/review/review_truth_editor.hpp"

#include "parkbot/ui/review/review_figures.hpp"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace parkbot::ui::review {

namespace {
/// A coordinate cell: empty is "not given"; anything else must be a number.
std::optional<double> coordinate(const QTableWidgetItem* item, bool* bad)
{
    const QString text = item ? item->text().trimmed() : QString();
    if (text.isEmpty())
        return std::nullopt;
    bool ok = false;
    const double v = QLocale().toDouble(text, &ok);
    if (ok)
        return v;
    const double c = text.toDouble(&ok); // "52.5" typed in a locale with decimal commas
    if (ok)
        return c;
    *bad = true;
    return std::nullopt;
}
} // namespace

ReviewTruthEditor::ReviewTruthEditor(QWidget* parent)
    : QGroupBox(tr("Ground truth (the operator's count after the trial)"), parent)
{
    setObjectName(QStringLiteral("truthEditor"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
    placed_ = countBox(QStringLiteral("truthPlaced"), tr("Litter items placed on (or found in) the field before the trial"));
    drivenOver_ = countBox(QStringLiteral("truthDrivenOver"), tr("Items the robot's camera patch passed over (any part of them)"));
    detected_ = countBox(QStringLiteral("truthDetected"), tr("Of those driven over, items the robot detected"));
    picked_ = countBox(QStringLiteral("truthPicked"), tr("Of those detected, items the rake picked up"));
    collected_ = countBox(QStringLiteral("truthCollected"), tr("Items gone from the field after the trial, however they were removed"));
    falseDetections_ = countBox(QStringLiteral("truthFalseDetections"), tr("Detections where there was no litter"));
    distractors_ = countBox(QStringLiteral("truthDistractors"), tr("Things that are not litter (leaves, stones) the rake picked up"));
    form->addRow(tr("Items placed:"), placed_);
    form->addRow(tr("Driven over:"), drivenOver_);
    form->addRow(tr("Detected (of driven over):"), detected_);
    form->addRow(tr("Picked (of detected):"), picked_);
    form->addRow(tr("Items collected in all:"), collected_);
    form->addRow(tr("False detections:"), falseDetections_);
    form->addRow(tr("Distractors picked:"), distractors_);
    layout->addLayout(form);

    auto* itemsLabel = new QLabel(tr("Items one by one (optional; position in decimal degrees):"), this);
    itemsLabel->setWordWrap(true);
    layout->addWidget(itemsLabel);
    items_ = new QTableWidget(0, ItemColumnCount, this);
    items_->setObjectName(QStringLiteral("truthItems"));
    items_->setHorizontalHeaderLabels({tr("Kind"), tr("Latitude"), tr("Longitude"), tr("Collected")});
    items_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    items_->horizontalHeader()->setStretchLastSection(true);
    items_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    items_->setMinimumHeight(110);
    items_->setToolTip(tr("One row per item: what it is, where it lay (optional) and whether it was collected"));
    itemsLabel->setBuddy(items_);
    connect(items_, &QTableWidget::itemChanged, this, [this] { revalidate(); });
    layout->addWidget(items_);
    auto* buttons = new QHBoxLayout;
    add_ = new QPushButton(tr("&Add item"), this);
    add_->setObjectName(QStringLiteral("truthAddItem"));
    add_->setToolTip(tr("Add a row for one more item"));
    connect(add_, &QPushButton::clicked, this, &ReviewTruthEditor::addItem);
    remove_ = new QPushButton(tr("&Remove item"), this);
    remove_->setObjectName(QStringLiteral("truthRemoveItem"));
    remove_->setToolTip(tr("Remove the selected item's row"));
    connect(remove_, &QPushButton::clicked, this, &ReviewTruthEditor::removeSelectedItem);
    save_ = new QPushButton(tr("&Save ground truth"), this);
    save_->setObjectName(QStringLiteral("truthSave"));
    save_->setToolTip(tr("Write this count to the trial (it replaces an earlier count by the operator)"));
    connect(save_, &QPushButton::clicked, this, [this] {
        if (problems().isEmpty())
            emit saveRequested();
    });
    buttons->addWidget(add_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    buttons->addWidget(save_);
    layout->addLayout(buttons);

    problems_ = new QLabel(this);
    problems_->setObjectName(QStringLiteral("truthProblems"));
    problems_->setWordWrap(true);
    problems_->setTextFormat(Qt::PlainText);
    problems_->setStyleSheet(QStringLiteral("QLabel { color: #8a0000; font-weight: bold; }"));
    layout->addWidget(problems_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("truthStatus"));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::PlainText);
    layout->addWidget(status_);
    revalidate();
}

QSpinBox* ReviewTruthEditor::countBox(const QString& objectName, const QString& tooltip)
{
    auto* box = new QSpinBox(this);
    box->setObjectName(objectName);
    box->setRange(0, 100000);
    box->setToolTip(tooltip);
    box->setMinimumWidth(100);
    connect(box, &QSpinBox::valueChanged, this, [this] { revalidate(); });
    return box;
}

void ReviewTruthEditor::setTruth(const std::optional<records::GroundTruthRow>& operatorTruth,
                                 const std::vector<records::GroundTruthItemRow>& items, const records::TableIv& recorded)
{
    filling_ = true;
    if (operatorTruth) {
        placed_->setValue(operatorTruth->itemsTotal);
        drivenOver_->setValue(operatorTruth->drivenOver);
        detected_->setValue(operatorTruth->detected);
        picked_->setValue(operatorTruth->pickedOfDetected);
        collected_->setValue(operatorTruth->itemsCollected);
        falseDetections_->setValue(operatorTruth->falseDetections);
        distractors_->setValue(operatorTruth->distractorsPicked);
    } else {
        placed_->setValue(recorded.items);
        drivenOver_->setValue(recorded.drivenOver);
        detected_->setValue(recorded.detected);
        picked_->setValue(recorded.pickedOfDetected);
        collected_->setValue(recorded.pickedOfDetected + recorded.removedOutsideChain);
        falseDetections_->setValue(recorded.falseDetections);
        distractors_->setValue(recorded.distractorsPicked);
    }
    items_->setRowCount(0);
    for (const records::GroundTruthItemRow& it : items) {
        addItem();
        const int r = items_->rowCount() - 1;
        items_->item(r, ItemKind)->setText(QString::fromStdString(it.kind));
        items_->item(r, ItemLat)->setText(it.lat_deg ? QString::number(*it.lat_deg, 'f', 8) : QString());
        items_->item(r, ItemLon)->setText(it.lon_deg ? QString::number(*it.lon_deg, 'f', 8) : QString());
        items_->item(r, ItemCollected)->setCheckState(it.collected ? Qt::Checked : Qt::Unchecked);
    }
    filling_ = false;
    status_->clear();
    revalidate();
}

records::GroundTruthRow ReviewTruthEditor::truth() const
{
    records::GroundTruthRow t;
    t.source = "operator";
    t.itemsTotal = placed_->value();
    t.itemsCollected = collected_->value();
    t.drivenOver = drivenOver_->value();
    t.detected = detected_->value();
    t.pickedOfDetected = picked_->value();
    t.falseDetections = falseDetections_->value();
    t.distractorsPicked = distractors_->value();
    return t;
}

std::vector<records::GroundTruthItemRow> ReviewTruthEditor::items() const
{
    std::vector<records::GroundTruthItemRow> out;
    for (int r = 0; r < items_->rowCount(); ++r) {
        records::GroundTruthItemRow it;
        it.kind = items_->item(r, ItemKind) ? items_->item(r, ItemKind)->text().trimmed().toStdString() : std::string();
        bool bad = false;
        it.lat_deg = coordinate(items_->item(r, ItemLat), &bad);
        it.lon_deg = coordinate(items_->item(r, ItemLon), &bad);
        it.collected = items_->item(r, ItemCollected) && items_->item(r, ItemCollected)->checkState() == Qt::Checked;
        out.push_back(it);
    }
    return out;
}

QStringList ReviewTruthEditor::problems() const
{
    QStringList p;
    for (int r = 0; r < items_->rowCount(); ++r) {
        for (int c : {int(ItemLat), int(ItemLon)}) {
            bool bad = false;
            coordinate(items_->item(r, c), &bad);
            if (bad)
                p << tr("Item %1: %2 \u201c%3\u201d is not a number.")
                         .arg(r + 1)
                         .arg(c == ItemLat ? tr("latitude") : tr("longitude"), items_->item(r, c)->text());
        }
    }
    p << validateOperatorTruth(truth(), items());
    return p;
}

void ReviewTruthEditor::revalidate()
{
    if (filling_)
        return;
    const QStringList p = problems();
    problems_->setText(p.isEmpty() ? QString() : tr("Cannot save yet:") + QStringLiteral("\n\u26a0 ") + p.join(QStringLiteral("\n\u26a0 ")));
    problems_->setVisible(!p.isEmpty());
    save_->setEnabled(editable_ && p.isEmpty());
}

void ReviewTruthEditor::setStatus(const QString& text, bool ok)
{
    status_->setText((ok ? QStringLiteral("\u2714 ") : QStringLiteral("\u26a0 ")) + text);
    status_->setStyleSheet(ok ? QStringLiteral("QLabel { color: #0b5d1e; font-weight: bold; }")
                              : QStringLiteral("QLabel { color: #8a0000; font-weight: bold; }"));
}

void ReviewTruthEditor::setEditable(bool editable, const QString& whyNot)
{
    editable_ = editable;
    for (QWidget* w : std::initializer_list<QWidget*>{placed_, collected_, drivenOver_, detected_, picked_, falseDetections_, distractors_,
                                                      items_, add_, remove_})
        w->setEnabled(editable);
    save_->setToolTip(editable ? tr("Write this count to the trial (it replaces an earlier count by the operator)") : whyNot);
    if (!editable && !whyNot.isEmpty())
        setStatus(whyNot, false);
    revalidate();
}

QString ReviewTruthEditor::problemsText() const
{
    return problems_->text();
}

QString ReviewTruthEditor::statusText() const
{
    return status_->text();
}

void ReviewTruthEditor::addItem()
{
    const bool wasFilling = filling_;
    filling_ = true;
    const int r = items_->rowCount();
    items_->insertRow(r);
    items_->setItem(r, ItemKind, new QTableWidgetItem(wasFilling ? QString() : tr("bottle")));
    items_->setItem(r, ItemLat, new QTableWidgetItem);
    items_->setItem(r, ItemLon, new QTableWidgetItem);
    auto* collected = new QTableWidgetItem(tr("collected"));
    collected->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
    collected->setCheckState(Qt::Unchecked);
    items_->setItem(r, ItemCollected, collected);
    filling_ = wasFilling;
    if (!wasFilling) {
        items_->setCurrentCell(r, ItemKind);
        revalidate();
    }
}

void ReviewTruthEditor::removeSelectedItem()
{
    const int r = items_->currentRow();
    if (r < 0)
        return;
    items_->removeRow(r);
    revalidate();
}

} // namespace parkbot::ui::review
