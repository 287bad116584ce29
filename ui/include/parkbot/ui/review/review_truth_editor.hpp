#pragma once
// The operator's ground truth of a trial, entered afterwards (records::TrialStore::
// setOperatorTruth): how many items were placed, driven over, detected, picked of the
// detected, collected in all, false detections and distractors picked, and optionally the
// items one by one (kind, position, collected). Checked as the operator types (the paper's
// figures nest: placed ⊇ driven over ⊇ detected ⊇ picked); Save is enabled only when the
// count is consistent, and every problem is written out.

#include "parkbot/records/rows.hpp"

#include <QGroupBox>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace parkbot::ui::review {

class ReviewTruthEditor : public QGroupBox {
    Q_OBJECT
public:
    enum ItemColumn { ItemKind, ItemLat, ItemLon, ItemCollected, ItemColumnCount };

    explicit ReviewTruthEditor(QWidget* parent = nullptr);

    /// Fills the form: from the operator's earlier count when there is one, else from the
    /// recorded figures (so the operator corrects them rather than starting from zero).
    void setTruth(const std::optional<records::GroundTruthRow>& operatorTruth, const std::vector<records::GroundTruthItemRow>& items,
                  const records::TableIv& recorded);
    /// What the form says now (source "operator", t_us 0: the store stamps it).
    records::GroundTruthRow truth() const;
    std::vector<records::GroundTruthItemRow> items() const;
    /// The problems of the form now (empty: it can be saved).
    QStringList problems() const;
    /// A line under the form: what happened to the last save.
    void setStatus(const QString& text, bool ok);
    void setEditable(bool editable, const QString& whyNot = {});

    QSpinBox* placedBox() const { return placed_; }
    QSpinBox* collectedBox() const { return collected_; }
    QSpinBox* drivenOverBox() const { return drivenOver_; }
    QSpinBox* detectedBox() const { return detected_; }
    QSpinBox* pickedBox() const { return picked_; }
    QSpinBox* falseDetectionsBox() const { return falseDetections_; }
    QSpinBox* distractorsBox() const { return distractors_; }
    QTableWidget* itemsTable() const { return items_; }
    QPushButton* saveButton() const { return save_; }
    QString problemsText() const;
    QString statusText() const;

public slots:
    void addItem();
    void removeSelectedItem();

signals:
    /// Save was pressed with a consistent form.
    void saveRequested();

private:
    void revalidate();
    QSpinBox* countBox(const QString& objectName, const QString& tooltip);

    QSpinBox* placed_;
    QSpinBox* collected_;
    QSpinBox* drivenOver_;
    QSpinBox* detected_;
    QSpinBox* picked_;
    QSpinBox* falseDetections_;
    QSpinBox* distractors_;
    QTableWidget* items_;
    QPushButton* add_;
    QPushButton* remove_;
    QPushButton* save_;
    QLabel* problems_;
    QLabel* status_;
    bool editable_ = true;
    bool filling_ = false;
};

} // namespace parkbot::ui::review
