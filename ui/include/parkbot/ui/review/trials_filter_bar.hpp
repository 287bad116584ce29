#pragma once
// The filters above the trials table: field, robot and outcome (lists of what the listed
// trials hold, "Any" first), a started-from / started-to date pair each switched on by its
// own check box, and "Clear". It drives a TrialsFilterProxy.

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QPushButton;

namespace parkbot::records {
struct TrialRow;
}

namespace parkbot::ui::review {

class TrialsFilterProxy;

class TrialsFilterBar : public QWidget {
    Q_OBJECT
public:
    explicit TrialsFilterBar(TrialsFilterProxy* proxy, QWidget* parent = nullptr);

    /// Refills the field and robot lists from the trials (keeps the current choice when still listed).
    void setChoices(const std::vector<records::TrialRow>& trials);

    QComboBox* fieldCombo() const { return field_; }
    QComboBox* robotCombo() const { return robot_; }
    QComboBox* outcomeCombo() const { return outcome_; }
    QCheckBox* fromCheck() const { return fromOn_; }
    QCheckBox* toCheck() const { return toOn_; }
    QDateEdit* fromEdit() const { return from_; }
    QDateEdit* toEdit() const { return to_; }

public slots:
    void clear();

private:
    void apply();

    TrialsFilterProxy* proxy_;
    QComboBox* field_ = nullptr;
    QComboBox* robot_ = nullptr;
    QComboBox* outcome_ = nullptr;
    QCheckBox* fromOn_ = nullptr;
    QCheckBox* toOn_ = nullptr;
    QDateEdit* from_ = nullptr;
    QDateEdit* to_ = nullptr;
    QPushButton* clear_ = nullptr;
    bool filling_ = false;
};

} // namespace parkbot::ui::review
